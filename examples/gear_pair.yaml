# A gear pair with an inertia on each side: derivative causality.
# The motor torque drives J1; the gear (TF) ties the output speed to the input speed, so J2 cannot
# have a state of its own. powerbond eliminates it: the effective inertia seen by the motor is
# J1 + J2 / n^2 with n = w_in / w_out ... here written with the convention f_out = n f_in.
name: gear_pair
parameters:
  T0: 10.0       # motor torque [N m]
  J1: 0.02       # motor-side inertia [kg m^2]
  J2: 0.5        # load-side inertia [kg m^2]
  n: 0.25        # speed ratio w_out / w_in (f_out = n f_in) [-]
  b: 0.05        # load-side viscous friction [N m s/rad]
elements:
  motor:   {type: Se, effort: T0}
  shaft_in:  {type: '1'}
  J_in:    {type: I, inertia: J1}
  gear:    {type: TF, ratio: n}
  shaft_out: {type: '1'}
  J_out:   {type: I, inertia: J2}
  friction: {type: R, resistance: b}
bonds:
  - [motor, shaft_in]
  - [shaft_in, J_in]
  - [shaft_in, gear]
  - [gear, shaft_out]
  - [shaft_out, J_out]
  - [shaft_out, friction]
simulation:
  t_end: 20
