# The built-in compact sedan: a 2004 Chevrolet Optra-like car (2.0 L, four-speed automatic), its
# slots filled from the part library (docs/vehicles.md). Swap a part by changing its `file:`.
# Signals in SI: speeds [m/s, rad/s], torques [N m], forces [N], fuel [kg/s].
name: sedan
description: >
  Compact sedan, 2.0 L mean-value engine, torque converter, four-speed automatic with a shift
  schedule, final drive and half shafts, driven front wheels with brakes and slip tyres, body with
  road load, heave and pitch on struts (the front tyres' load follows them); a PI driver with
  feed-forward follows the speed trace v_ref.
parameters: {}
tables:             # the road: grade (rise/run) over distance [m]; replaced by `--road FILE.csv`
  road_grade: {x: [0, 1000000], values: [0, 0]}
inputs:             # the drive cycle: replaced by `powerbond vehicle simulate --cycle`
  v_ref: {t: [0, 5, 15, 25, 30], values: [0, 0, 10, 10, 0]}            # speed trace [m/s]
  a_ref: {t: [0, 5, 5.01, 15, 15.01, 25, 25.01, 30], values: [0, 0, 1.0, 1.0, 0, 0, -2.0, -2.0]}   # its slope [m/s^2]
signals:            # what the vehicle command reports
  vehicle_speed: body.chassis.f
  engine_speed: engine.w
  gear: gearbox.gear
  fuel_rate: engine.fuel_rate
  fuel_used: engine.fuel_used
  distance: body.distance
  manifold_pressure: engine.manifold_pressure
  throttle: driver.throttle
  brake: driver.brake
elements:
  front_axle: {type: '1'}     # the two tyres' forces add at the body's speed
submodels:
  engine:       {file: parts/engine.yaml, signals: {throttle: driver.throttle}}
  converter:    {file: parts/torque_converter.yaml, signals: {lockup: gearbox.lockup}}
  gearbox:      {file: parts/gearbox.yaml, signals: {vehicle_speed: vehicle_speed, throttle: driver.throttle}}
  final_drive:  {file: parts/final_drive.yaml}
  wheel_left:   {file: parts/wheel.yaml, signals: {brake: driver.brake}}
  wheel_right:  {file: parts/wheel.yaml, signals: {brake: driver.brake}}
  tyre_left:    {file: parts/tyre_magic.yaml, signals: {vehicle_speed: vehicle_speed, normal_load: body.front_load/2}}
  tyre_right:   {file: parts/tyre_magic.yaml, signals: {vehicle_speed: vehicle_speed, normal_load: body.front_load/2}}
  body:         {file: parts/body_pitch.yaml, signals: {grade: road_grade(body.distance)}}   # heave and pitch on struts; parts/body.yaml: longitudinal only
  driver:
    file: parts/driver_pi.yaml
    parameters: {m_eq: body.m_eq, F_0: body.F_0, F_1: body.F_1, F_2: body.F_2,
                 R_FD: final_drive.R_FD, r_w: wheel_left.r_w, F_brake_max: 2*wheel_left.T_b_max/wheel_left.r_w}
    signals: {v_ref: v_ref, a_ref: a_ref, vehicle_speed: vehicle_speed, ratio: gearbox.ratio}
bonds:
  - [engine.shaft, converter.input]
  - [converter.output, gearbox.input]
  - [gearbox.output, final_drive.input]
  - [final_drive.left, wheel_left.axle]
  - [final_drive.right, wheel_right.axle]
  - [wheel_left.contact, tyre_left.rim]
  - [wheel_right.contact, tyre_right.rim]
  - [tyre_left.road, front_axle]
  - [tyre_right.road, front_axle]
  - [front_axle, body.drive]
simulation: {t_end: 30, method: ros2, dt: 0.01, output_dt: 0.1}   # ROS2 10 ms: fuel within 5e-5 of RK4 at 1 ms over UDDS, HWFET, US06 (docs/benchmarks-vehicle-methods.md)
