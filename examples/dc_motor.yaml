# A DC motor (gyrator) driving an inertia: armature voltage -> current -> torque -> speed.
# GY with ratio K: e_in = K f_out (back-emf = K w), e_out = K f_in (torque = K i).
name: dc_motor
parameters:
  U: 24.0       # armature voltage [V]
  R_a: 1.2      # armature resistance [ohm]
  L_a: 0.005    # armature inductance [H]
  K: 0.08       # torque constant = back-emf constant [N m/A = V s/rad]
  J: 0.0004     # rotor + load inertia [kg m^2]
  b: 0.0001     # viscous friction [N m s/rad]
elements:
  supply:    {type: Se, effort: U}
  armature:  {type: '1'}
  resistance: {type: R, resistance: R_a}
  inductance: {type: I, inertia: L_a}
  motor:     {type: GY, ratio: K}
  rotor:     {type: '1'}
  inertia:   {type: I, inertia: J}
  friction:  {type: R, resistance: b}
bonds:
  - [supply, armature]
  - [armature, resistance]
  - [armature, inductance]
  - [armature, motor]
  - [motor, rotor]
  - [rotor, inertia]
  - [rotor, friction]
simulation:
  t_end: 0.5
