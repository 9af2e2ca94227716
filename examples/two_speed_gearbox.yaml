# A two-speed gearbox that shifts on vehicle speed with hysteresis: a motor torque drives a vehicle
# through the gear ratio and a wheel radius; it shifts up above v_up in first gear and down below
# v_down in second. The gap between the thresholds keeps it from hunting between gears.
# Closed form (docs/events.md): in gear g the speed approaches F_g/c with F_g = T0*i_g/r_w and the
# time constant m/c, so the upshift comes at -(m/c)*ln(1 - v_up*c/F_1) and the downshift, coasting
# from t_coast, at t_coast + (m/c)*ln(v(t_coast)/v_down).
name: two_speed_gearbox
parameters:
  T0: 200.0      # motor torque while driving [N m]
  t_coast: 20.0  # the motor torque drops to zero here [s]
  i1: 10.0       # first gear ratio (motor speed / wheel speed) [-]
  i2: 5.0        # second gear ratio [-]
  r_w: 0.3       # wheel radius [m]
  m: 1000.0      # vehicle mass [kg]
  c: 100.0       # linear drag [N s/m]
  v_up: 15.0     # upshift above this speed in first gear [m/s]
  v_down: 10.0   # downshift below this speed in second gear [m/s]
discrete:
  gear: 1
elements:
  motor:    {type: Se, effort: "T0 if t < t_coast else 0"}
  gearbox:  {type: MTF, ratio: "r_w/i1 if gear == 1 else r_w/i2"}  # f_out = ratio*f_in: v = r_w*w/i
  road:     {type: '1'}
  vehicle:  {type: I, inertia: m}
  drag:     {type: R, resistance: c}
bonds:
  - [motor, gearbox]
  - [gearbox, road]
  - [road, vehicle]
  - [road, drag]
events:
  upshift:   {when: vehicle.f > v_up, if: gear == 1, do: {gear: 2}}
  downshift: {when: vehicle.f < v_down, if: gear == 2, do: {gear: 1}}
signals:
  motor_speed: motor.f   # [rad/s]
simulation:
  t_end: 40
  method: rk4
  dt: 0.001
  output_dt: 0.01
