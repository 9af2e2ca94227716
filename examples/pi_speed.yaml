# A PI speed controller drives an inertia along a speed trace read from a CSV file.
# torque = clamp(kp*error + ki*integral, -T_max, T_max), error = w_ref - w, d integral/dt = error;
# the inertia has viscous friction b. Replace the trace with
#   powerbond simulate examples/pi_speed.yaml --input w_ref=my_trace.csv:speed
name: pi_speed
parameters:
  J: 0.5         # inertia [kg m^2]
  b: 0.02        # viscous friction [N m s/rad]
  kp: 4.0        # proportional gain [N m s/rad]
  ki: 20.0       # integral gain [N m/rad]
  T_max: 200.0   # torque limit [N m]
inputs:
  w_ref: {file: data/speed_trace.csv, column: speed}  # [rad/s]
signals:
  error: w_ref - shaft.f
  integral: {der: error}
  command: clamp(kp*error + ki*integral, -T_max, T_max)
elements:
  motor:    {type: MSe, effort: command}
  shaft:    {type: '1'}
  rotor:    {type: I, inertia: J}
  friction: {type: R, resistance: b}
bonds:
  - [motor, shaft]
  - [shaft, rotor]
  - [shaft, friction]
simulation:
  t_end: 12
  method: rk4
  dt: 0.001
  output_dt: 0.01
