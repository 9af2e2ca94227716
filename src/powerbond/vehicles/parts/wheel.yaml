# A wheel with its brake (seed 000 §3.2.3, §4.3): the wheel's inertia on its axle and a stick–slip
# brake of capacity T_b,max x brake (docs/conventions.md §6: a stopped car stays stopped), the
# rolling radius turning the axle's torque into the force at the contact patch.
#   J_w dw/dt = T_axle - T_brake - r_w F,   v_rim = r_w w
# Signal input: brake (0..1).
name: wheel
parameters:
  r_w: 0.305        # rolling radius [m] (195/55 R15: 0.311 m unloaded)
  J_w: 0.9          # wheel, tyre, brake disc and hub [kg m^2]
  T_b_max: 1250     # brake torque at full pedal [N m]
signals:
  brake: 0
elements:
  hub:      {type: '1'}                                   # wheel speed w [rad/s]
  inertia:  {type: I, inertia: J_w}
  brakes:   {type: R, friction: "T_b_max*clamp(brake, 0, 1)"}
  radius:   {type: TF, ratio: r_w}                        # T = r_w F, v_rim = r_w w
  rim:      {type: '1'}                                   # rim speed r_w w (alone: no force on it)
bonds:
  - [hub, inertia]
  - [hub, brakes]
  - [hub, radius]
  - [radius, rim]
ports:
  axle:    {element: hub, domain: rotational}
  contact: {element: rim, domain: translational}
simulation: {t_end: 1}
