# A clutch of capacity T_c between a driving inertia J1 and an output inertia J2 on a spring k to
# ground: linearised (docs/activity.md "Held clutches"), held it is (J1 + J2) on k, sqrt(k/(J1 + J2))
# = 11.95 rad/s; slipping, its torque does not depend on the states and J2 rings alone on k,
# sqrt(k/J2) = 22.36 rad/s (tests/test_linearize_friction.py).
name: clutch_on_a_spring
parameters: {J1: 0.5, J2: 0.2, k: 100, T_c: 50}
elements:
  drive: {type: '1'}
  J_a: {type: I, inertia: J1}
  clutch: {type: R, friction: T_c}
  out: {type: '1'}
  J_b: {type: I, inertia: J2}
  spring: {type: C, stiffness: k}
  slip: {type: '0'}
bonds:
  - [drive, J_a]
  - [drive, slip]
  - [slip, clutch]
  - [slip, out]
  - [out, J_b]
  - [out, spring]
simulation: {t_end: 1, method: rk4, dt: 0.001}
