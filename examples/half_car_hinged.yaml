# Half car with hinged-arm suspension (seed 001 §3.3.3, Fig. 3.10-3.11; 12 states as in App. IV).
# The body (heave, pitch) rides on two suspension arms (front, rear). Each arm is a rigid body with
# its own mass and pitch inertia, joined to the body by two spring-damper sets, one on each side of
# the arm's centre (at +d and -d along the car), and to the road by a tyre spring-damper at its centre.
# Gravity acts on every mass; the springs start at their static deflections, so the car starts at rest
# in equilibrium and only the bump moves it. States: 6 momenta (body heave and pitch, arm heave and
# rotation x 2) and 6 spring deflections (2 sets x 2 arms + 2 tyres), as in the seed's App. IV code.
# Parameters: body values from seed 001 Table 3.2; each spring set carries half of Table 3.2's
# suspension stiffness and damping; arm and tyre values are typical passenger-car figures
# (docs/examples.md gives the reasoning).
name: half_car_hinged
parameters:
  m: 1080                 # body mass [kg] (Table 3.2)
  J: 250                  # body pitch inertia [kg m^2] (Table 3.2)
  a: 1.1                  # centre of gravity to rear axle [m]
  b: 0.9                  # centre of gravity to front axle [m]
  d: 0.15                 # half distance between the two spring sets of an arm [m]
  m_arm: 40               # arm + wheel mass [kg]
  J_arm: 1.5              # arm pitch inertia about its centre [kg m^2]
  k_set: 10000            # stiffness of one spring set [N/m] (two sets = Table 3.2's 20000)
  c_set: 50               # damping of one set [N s/m] (two sets = Table 3.2's 100)
  k_tyre: 200000          # tyre radial stiffness [N/m]
  c_tyre: 200             # tyre damping [N s/m]
  g: 9.81                 # gravity [m/s^2]
  h: 0.1                  # bump height [m]
  l: 0.3                  # bump length [m]
  v: 15.0                 # forward speed [m/s] (Fig. 3.13)
  t_r: (a + b) / v        # the rear wheel meets the bump this much later [s]
  F_front: m*g*a/(a + b)  # static load of the body on the front arm [N]
  F_rear: m*g*b/(a + b)   # static load of the body on the rear arm [N]
elements:
  road_f: {type: Sf, flow: "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"}   # vertical road velocity under the front tyre
  road_r: {type: Sf, flow: "h*pi*v/l*cos(pi*v*(t - t_r)/l) if t_r <= t <= t_r + l/v else 0"}
  weight: {type: Se, effort: -m*g}
  weight_f: {type: Se, effort: -m_arm*g}
  weight_r: {type: Se, effort: -m_arm*g}
  heave: {type: '1'}   # body vertical velocity
  pitch: {type: '1'}   # body pitch rate
  body: {type: I, inertia: m}
  body_J: {type: I, inertia: J}
  arm_f: {type: '1'}   # front arm vertical velocity
  arm_f_rot: {type: '1'}   # arm rotation rate
  mass_f: {type: I, inertia: m_arm}
  inertia_f: {type: I, inertia: J_arm}
  tyre_f: {type: '0'}
  tyre_f_strut: {type: '1'}
  tyre_f_spring: {type: C, stiffness: k_tyre, q0: (F_front + m_arm*g)/k_tyre}
  tyre_f_damper: {type: R, resistance: c_tyre}
  set1f: {type: '0'}   # spring set 1: arm point at d, body point at b + (d)
  set1f_strut: {type: '1'}
  set1f_spring: {type: C, stiffness: k_set, q0: F_front/2/k_set}
  set1f_damper: {type: R, resistance: c_set}
  set1f_arm: {type: TF, ratio: d}   # f_out = n f_in: point velocity = offset x arm rate
  set1f_lever: {type: TF, ratio: 1/(b + (d))}   # body pitch rate = point velocity / lever
  set2f: {type: '0'}   # spring set 2: arm point at -d, body point at b + (-d)
  set2f_strut: {type: '1'}
  set2f_spring: {type: C, stiffness: k_set, q0: F_front/2/k_set}
  set2f_damper: {type: R, resistance: c_set}
  set2f_arm: {type: TF, ratio: -d}   # f_out = n f_in: point velocity = offset x arm rate
  set2f_lever: {type: TF, ratio: 1/(b + (-d))}   # body pitch rate = point velocity / lever
  arm_r: {type: '1'}   # rear arm vertical velocity
  arm_r_rot: {type: '1'}   # arm rotation rate
  mass_r: {type: I, inertia: m_arm}
  inertia_r: {type: I, inertia: J_arm}
  tyre_r: {type: '0'}
  tyre_r_strut: {type: '1'}
  tyre_r_spring: {type: C, stiffness: k_tyre, q0: (F_rear + m_arm*g)/k_tyre}
  tyre_r_damper: {type: R, resistance: c_tyre}
  set1r: {type: '0'}   # spring set 1: arm point at d, body point at -a + (d)
  set1r_strut: {type: '1'}
  set1r_spring: {type: C, stiffness: k_set, q0: F_rear/2/k_set}
  set1r_damper: {type: R, resistance: c_set}
  set1r_arm: {type: TF, ratio: d}   # f_out = n f_in: point velocity = offset x arm rate
  set1r_lever: {type: TF, ratio: 1/(-a + (d))}   # body pitch rate = point velocity / lever
  set2r: {type: '0'}   # spring set 2: arm point at -d, body point at -a + (-d)
  set2r_strut: {type: '1'}
  set2r_spring: {type: C, stiffness: k_set, q0: F_rear/2/k_set}
  set2r_damper: {type: R, resistance: c_set}
  set2r_arm: {type: TF, ratio: -d}   # f_out = n f_in: point velocity = offset x arm rate
  set2r_lever: {type: TF, ratio: 1/(-a + (-d))}   # body pitch rate = point velocity / lever
bonds:
  - [weight, heave]
  - [heave, body]
  - [pitch, body_J]
  - [weight_f, arm_f]
  - [arm_f, mass_f]
  - [arm_f_rot, inertia_f]
  - [road_f, tyre_f]
  - [tyre_f, tyre_f_strut]
  - [tyre_f_strut, tyre_f_spring]
  - [tyre_f_strut, tyre_f_damper]
  - [tyre_f, arm_f]
  - [arm_f, set1f]
  - [arm_f_rot, set1f_arm]
  - [set1f_arm, set1f]
  - [set1f, set1f_strut]
  - [set1f_strut, set1f_spring]
  - [set1f_strut, set1f_damper]
  - [set1f, heave]
  - [set1f, set1f_lever]
  - [set1f_lever, pitch]
  - [arm_f, set2f]
  - [arm_f_rot, set2f_arm]
  - [set2f_arm, set2f]
  - [set2f, set2f_strut]
  - [set2f_strut, set2f_spring]
  - [set2f_strut, set2f_damper]
  - [set2f, heave]
  - [set2f, set2f_lever]
  - [set2f_lever, pitch]
  - [weight_r, arm_r]
  - [arm_r, mass_r]
  - [arm_r_rot, inertia_r]
  - [road_r, tyre_r]
  - [tyre_r, tyre_r_strut]
  - [tyre_r_strut, tyre_r_spring]
  - [tyre_r_strut, tyre_r_damper]
  - [tyre_r, arm_r]
  - [arm_r, set1r]
  - [arm_r_rot, set1r_arm]
  - [set1r_arm, set1r]
  - [set1r, set1r_strut]
  - [set1r_strut, set1r_spring]
  - [set1r_strut, set1r_damper]
  - [set1r, heave]
  - [set1r, set1r_lever]
  - [set1r_lever, pitch]
  - [arm_r, set2r]
  - [arm_r_rot, set2r_arm]
  - [set2r_arm, set2r]
  - [set2r, set2r_strut]
  - [set2r_strut, set2r_spring]
  - [set2r_strut, set2r_damper]
  - [set2r, heave]
  - [set2r, set2r_lever]
  - [set2r_lever, pitch]
simulation:
  t_end: 3
