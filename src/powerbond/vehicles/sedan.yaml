# The built-in compact sedan: a 2004 Chevrolet Optra-like car (2.0 L, four-speed automatic), its
# slots filled from the part library (docs/vehicles.md). Swap a part by changing its `file:`.
# Signals in SI: speeds [m/s, rad/s], torques [N m], forces [N], fuel [kg/s].
name: sedan
description: >
  Compact sedan, 2.0 L mean-value engine, torque converter, four-speed automatic with a shift
  schedule, final drive and half shafts, driven front wheels with brakes and slip tyres, body with
  road load; a PI driver with feed-forward follows the speed trace v_ref.
parameters:
  K_p: 3.0          # driver: proportional gain on the speed error [1/s]
  K_i: 1.0          # driver: integral gain [1/s^2]
  T_est: 150        # driver's estimate of the engine's torque at full throttle [N m]
  TR_est: 1.2       # and of the converter's torque ratio
  hold: 0.5         # brake held while the trace stands still
tables: {}
inputs:             # the drive cycle: replaced by `powerbond vehicle simulate --cycle`
  v_ref: {t: [0, 5, 15, 25, 30], values: [0, 0, 10, 10, 0]}            # speed trace [m/s]
  a_ref: {t: [0, 5, 15, 25, 30], values: [0, 1.0, 0, -2.0, -2.0]}     # its slope [m/s^2]
signals:
  vehicle_speed: body.chassis.f
  engine_speed: engine.w
  gear: gearbox.gear
  fuel_rate: engine.fuel_rate
  manifold_pressure: engine.manifold_pressure
  speed_error: v_ref - vehicle_speed
  error_integral: {der: "0 if (throttle >= 1 and speed_error > 0) or (brake >= 1 and speed_error < 0) else speed_error"}
  road_load: 0.5*body.rho_a*body.C_d*body.A_f*v_ref*abs(v_ref) + body.C_rr*body.m*body.g*tanh(v_ref/body.v_rr)
  force_demand: body.m_eq*(a_ref + K_p*speed_error + K_i*error_integral) + road_load            # [N]
  traction_max: T_est*TR_est*gearbox.ratio*final_drive.R_FD/wheels.r_w                        # [N]
  throttle: clamp(force_demand/traction_max, 0, 1)
  brake: "max(clamp(-force_demand*wheels.r_w/wheels.T_b_max, 0, 1), hold if v_ref < 0.01 and a_ref <= 0 else 0)"
submodels:
  engine:       {file: parts/engine.yaml, signals: {throttle: throttle}}
  converter:    {file: parts/torque_converter.yaml}
  gearbox:      {file: parts/gearbox.yaml, signals: {vehicle_speed: vehicle_speed, throttle: throttle}}
  final_drive:  {file: parts/final_drive.yaml}
  wheels:       {file: parts/wheels.yaml, signals: {brake: brake, vehicle_speed: vehicle_speed}}
  body:         {file: parts/body.yaml}
bonds:
  - [engine.shaft, converter.input]
  - [converter.output, gearbox.input]
  - [gearbox.output, final_drive.input]
  - [final_drive.output, wheels.axle]
  - [wheels.road, body.drive]
simulation: {t_end: 30, method: rk4, dt: 0.005, output_dt: 0.1}
