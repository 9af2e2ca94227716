# Park/drive engagement with the brakes on (seed 003 §VII, Fig. 14, Deur et al.): the engine idles at
# 80 rad/s and turns the converter's impeller (torque_converter.yaml); the turbine drives the
# four-speed planetary automatic (gearbox_planetary.yaml) in neutral, every pack open and dragging;
# from t_engage the forward and low/reverse clutches ramp to line pressure over t_ramp (1st gear),
# the turbine stops and the converter stalls against the wheels, held by the brakes at the ends of
# the half shafts with their lash (final_drive_backlash.yaml). docs/control-oriented.md §15.
# The lash is one element at the carrier (the seed's single backlash element).
#   stall: T_t = TR(0) c(0) w_i^2 = 2 x 4e-3 x 80^2 = 51.2 N m; each half shaft (1 + h) R_FD / 2 of it
name: planetary_engagement
parameters:
  w_idle: 80        # engine speed [rad/s]
  t_engage: 0.5     # the clutches' pressure starts to rise [s] (a large value: neutral throughout)
  t_ramp: 0.3       # to line pressure over [s]
  p_line: 1.0e6     # [Pa]
submodels:
  converter: {file: lib:torque_converter}
  gearbox:
    file: lib:gearbox_planetary
    signals:
      vehicle_speed: 0
      throttle: 0
      pressure_F: p_line*clamp((t - t_engage)/t_ramp, 0, 1)
      pressure_L: p_line*clamp((t - t_engage)/t_ramp, 0, 1)
      pressure_B: 0
      pressure_D: 0
      pressure_R: 0
  final_drive: {file: lib:final_drive_backlash}
elements:
  engine: {type: Sf, flow: w_idle}
  wheel_left: {type: Sf, flow: 0}     # braked
  wheel_right: {type: Sf, flow: 0}
bonds:
  - [engine, converter.input]
  - [converter.output, gearbox.input]
  - [gearbox.output, final_drive.input]
  - [final_drive.left, wheel_left]
  - [final_drive.right, wheel_right]
signals:
  shaft_torque: final_drive.axle_torque/2       # the left half shaft's torque [N m] (the open differential's half)
  shaft_spring_torque: final_drive.lash.e/2     # its spring's part (0 in the play)
  turbine_speed: gearbox.input_speed            # [rad/s]
simulation: {t_end: 2.5, method: rk4, dt: 1.0e-4, output_dt: 1.0e-3}
