# The control-oriented sedan (issue 20, seed 003: Deur, Petric, Asgari, Hrovat 2006): the built-in sedan
# (sedan.yaml) with the seed's parts in its slots (docs/sedan-planetary.md, docs/control-oriented.md):
#   etc          a slot of its own for the electronic throttle: the sedan's engine has no throttle part
#                to swap (its throttle body is inside engine.yaml and reads the signal `throttle`, 0..1
#                of the plate's travel), so the plate the slot positions is what the engine reads,
#                engine throttle = etc.throttle, its reference the driver's pedal, theta_ref =
#                theta_open x pedal (a linear pedal map). Filled with parts/throttle_lag.yaml, the seed's
#                own equivalent of the controlled throttle for simulating a slower engine control
#                (§III, Fig. 2(b): T_e_theta = 30 ms); `--part etc=throttle_electronic` puts in the dc
#                motor, return springs, LuGre friction and I-PD controller, which need steps of 2 ms
#                or less and the semi-implicit or mixed Euler (docs/sedan-planetary.md).
#   converter    parts/torque_converter_dynamic.yaml (the fluid inertia; the same lock-up signal)
#   gearbox      parts/gearbox_planetary.yaml (two planetary sets, five stick-slip clutches and bands,
#                the engine block on its mounts; gearbox.yaml's shift schedule); its block_torque is the
#                engine's reaction, -(combustion - crank friction) of engine.core (seed eq. (9)'s -tau_e):
#                at a cruise the mounts carry the whole unit's output torque
#   final_drive  parts/final_drive_backlash.yaml (one free play of 2 alpha_b = 0.03 rad with the half shafts'
#                compliance, at the carrier: the seed's single backlash element)
#   tyres        parts/tyre_lugre.yaml (lumped LuGre)
# Everything else (engine, wheels, body with pitch, PI driver, the road) is the sedan's. It states
# only what differs (docs/vehicles.md "base").
# Signals in SI: speeds [m/s, rad/s], torques [N m], forces [N], fuel [kg/s].
base: sedan.yaml
name: sedan_planetary
description: >
  Compact sedan with seed 003's control-oriented parts: 2.0 L mean-value engine behind an electronic
  throttle (the seed's equivalent 30 ms lag; the dc-motor throttle with its controller by part swap), torque converter with fluid inertia, four-speed planetary
  automatic (clutch-to-clutch shifts, engine block on its mounts), final drive with the driveline's lumped backlash,
  driven front wheels with brakes and LuGre tyres, body with road load, heave and pitch on struts; a PI
  driver with feed-forward follows the speed trace v_ref.
signals:
  plate_throttle: etc.throttle              # the electronic throttle's plate (0..1) the engine reads
  half_shaft_torque: final_drive.axle_torque  # both half shafts [N m]
submodels:
  etc:          {file: parts/throttle_lag.yaml, parameters: {theta_0_deg: 0},
                 signals: {theta_ref: etc.theta_open*driver.throttle}}
  engine:       {signals: {throttle: etc.throttle}}
  converter:    {file: parts/torque_converter_dynamic.yaml}
  gearbox:      {file: parts/gearbox_planetary.yaml,
                 signals: {block_torque: "-(engine.core.combustion.e - engine.core.friction.e)"}}
  final_drive:  {file: parts/final_drive_backlash.yaml}
  tyre_left:    {file: parts/tyre_lugre.yaml}
  tyre_right:   {file: parts/tyre_lugre.yaml}
# ROS2 at 10 ms, the sedan's step (fuel over UDDS 1e-4 from the 5 ms run's); the driveline's 5 Hz
# oscillation takes 2 ms: at 10 ms ROS2 itself damps it by zeta 0.076 (docs/sedan-planetary.md)
simulation: {t_end: 30, method: ros2, dt: 0.01, output_dt: 0.1}
