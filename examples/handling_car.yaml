# A handling car with roll, heave and pitch (issue 19; docs/handling.md): the planar car's forward and lateral
# velocities and yaw rate (examples/planar_car.yaml) plus the sprung mass's roll phi about a
# horizontal roll axis (phi > 0: the left side up, docs/conventions.md as examples/full_car.yaml),
# corner springs and dampers through motion ratios, anti-roll bars, camber and toe over wheel travel
# from kinematic tables, the lateral load transfer per axle from the roll DOF, and a steering rack
# with a compliant column against the front tyres' lateral forces through a mechanical trail.
#
# Masses. m = m_s + m_u: the sprung mass m_s rolls, its centre of gravity h_s above the roll axis
# (h_s = h_cs - h_ra; h_ra = (h_rc_f b + h_rc_r a) / L the roll axis under the CoG); the unsprung
# m_u does not roll. With v the lateral velocity of the roll axis (the base: where the tyres push),
# the sprung CoG moves sideways at v_s = v - h_s phi' (small roll), and the kinetic energy
#   T = 1/2 m_u v^2 + 1/2 m_s (v - h_s phi')^2 + 1/2 I_xs phi'^2  (I_xs about the sprung CoG)
#     = 1/2 m w^2 + 1/2 J_roll phi'^2,   w = v - (m_s h_s / m) phi',   J_roll = I_xs + (m_s m_u / m) h_s^2
# w is the lateral velocity of the whole car's CoG: two independent inertias, m on w and J_roll on
# phi' (no derivative causality), and v = w + (m_s h_s / m) phi' is a 0-junction of their flows
# (a TF of m_s h_s / m from the roll rate). The Euler coupling of the turning axes is the planar
# car's MGY of -m r between u and w. The tyres' lateral forces F_y act on v (at the roll axis):
#   m (w' + r u) = F_y,     J_roll phi'' = (m_s h_s / m) F_y - K_phi phi - C_phi phi' + m_s g h_s phi
# which is the yaw-roll model  m (v' + u r) - m_s h_s phi'' = F_y,
#   I_x phi'' - m_s h_s (v' + u r) = -(K_phi - m_s g h_s) phi - C_phi phi',  I_x = I_xs + m_s h_s^2.
# Gravity: the sprung CoG sinks by h_s phi^2 / 2 as it rolls (z' = -h_s phi phi', an MTF from the
# roll rate to a vertical junction with the weight -m_s g, an Se): the moment m_s g h_s phi.
#
# Corners. Each wheel travels (bump > 0) z = -(t/2) phi on the left, +(t/2) phi on the right (a TF
# from the roll rate); its spring and damper are compressed MR z (a TF of the motion ratio MR:
# wheel rate k_w = k MR^2, c_w = c MR^2). The anti-roll bar twists g (z_right - z_left) (TFs of
# +-g, g = MR_arb / l_arb: the drop link's ratio over the bar's arm), a C of its torsional
# stiffness k_bar. Roll stiffness and damping of each axle:
#   K_phi = k_w t^2 / 2 + K_arb,   K_arb = k_bar g^2 t^2,   C_phi = c_w t^2 / 2
# Normal loads, each wheel: static, plus the elastic part (its spring, damper and bar force at the
# wheel: per axle (K_phi phi + C_phi phi') / t in steady state and dynamics alike), plus the
# geometric part through the roll centre and the unsprung part (dynamic accelerations):
#   F_z = m g (b or a) / (2 L) + F_wheel -+ (m_s,i a_s h_rc,i + m_u,i a_u h_u) / t_i   (- left, + right)
# a_u = v' + u r (the base), a_s = a_u - h_s phi'' (the sprung CoG): from the inertias' efforts,
# an algebraic loop with the tyres' forces (linear in the loads: solved exactly).
#
# Tyres: the planar car's lateral magic formula with relaxation (tread deflection q a C, sliding
# |v_l| q / sigma an R), in the slip alpha_g = q / sigma - c_gamma * lean, the lean (the wheel's top
# towards +y) = -phi + camber(z) on the left, -phi - camber(z) on the right, camber(z) the kinematic
# table (top outward > 0; a double wishbone's -0.5 deg per 10 mm of bump front, -0.35 rear):
# camber thrust c_gamma C_alpha lean (docs/tyres.md's camber stiffness, c_gamma = 0.1). Toe over
# travel (bump steer; toe-in > 0: the wheel's front towards the centreline) from the tables toe_f,
# toe_r steers each wheel: delta_fl = delta - toe_f(z), delta_fr = delta + toe_f(z), delta_rl =
# -toe_r(z), delta_rr = toe_r(z); in roll both wheels of an axle steer eps phi, eps = s t / 2 (s the
# toe gain at zero travel [rad/m]): the roll steer (docs/handling.md). Shipped without (zero tables:
# a layout with no bump steer); each contact patch's velocity in its wheel's axes, at (x_i, y_i),
#   lateral = -sin(delta_i) (u - y_i r) + cos(delta_i) (v + x_i r)   (MTFs from u, v and r). Friction
# D (1 + p_dz (F_z - F_z0) / F_z0), F_z0 the axle's static corner load: the load sensitivity that lets
# the load transfer matter (p_dz = 0: cornering stiffness proportional to the load, no effect).
#
# Steering: the steering-wheel angle delta_sw(t) (a half-cosine step) as the rate of an Sf, the
# column's torsional compliance k_col (a C) between it and the pinion, the rack's ratio i_s
# (a TF of 1/i_s), the front wheels' steer axis (inertia J_kp, damping c_kp) on which each front
# tyre's lateral force acts through the mechanical trail t_m (a TF of -t_m into the contact: the
# contact patch, t_m behind the kingpin, slips sideways at -t_m delta'). The road wheels' angle
# delta = (delta_sw - column twist) / i_s; at rest delta = delta_sw / i_s - t_m F_yf / (k_col i_s^2).
#
# Track change beyond the roll centre's (tables track_f, track_r: the contact patch's outward shift
# [m] over travel [m], less the linear 2 h_rc z / t the roll centre holds; shipped at zero, roll
# centres that do not migrate): its slope s(z) (a central difference over 0.2 mm) moves the patch
# outward at s z' (an MTF from the wheel's travel into its contact junction, cos(delta) s, - on the
# right), and by the same MTF the tyre's lateral force jacks the wheel's travel, +-cos(delta) s F, a
# vertical force through the links that the wheel's load carries. A constant s raises the roll
# centre by s t / 2.
#
# Heave and pitch (the sprung mass's six degrees of freedom with u, w, r and phi). The sprung CoG
# heaves by z (up > 0; an I of m_s, the springs measured from the static position) and pitches by
# theta (nose up > 0) about a pitch axis h_pc under it (the pitch centre, one for braking and
# driving: h_pc = 0 no anti-dive, h_pc = h_cs all of it), h_p = h_cs - h_pc above it. As for the roll,
#   T = 1/2 m_u u^2 + 1/2 m_s (u - h_p theta')^2 + 1/2 I_ys theta'^2 = 1/2 m U^2 + 1/2 J_pitch theta'^2,
#   U = u - (m_s h_p / m) theta',   J_pitch = I_ys + (m_s m_u / m) h_p^2
# with u the base's forward velocity (where the tyres and the drive push: a 0-junction of U and a
# TF of m_s h_p / m from the pitch rate) and U the whole car's CoG (the Euler MGY's). Each corner at
# (x, y) travels -(z + x theta + y phi) (three TFs into a 0-junction); the weight's moment
# m_s g h_p theta by a second sink MTF, -h_p theta. The longitudinal load transfer, each wheel:
#   -+ (m_s a_sx h_pc + m_u a_ux h_u) / (2 L)        (- front, + rear; the geometric and unsprung part)
# a_ux = U' - r w + (m_s h_p / m) theta'' (the base), a_sx = a_ux - h_p theta'' (the sprung CoG),
# besides the springs' own share. The drive: the PI force until t_brake, then the brakes' -m a_brake
# (rising over t_brake_rise), both on the base.
# Typical mid-size values (assumed where not from examples/planar_car.yaml).
name: handling_car
parameters:
  m_s: {value: 1340, unit: kg, description: "sprung mass"}
  m_u: {value: 160, unit: kg, description: "unsprung mass, four corners"}
  m: m_s + m_u
  J_z: {value: 2500, unit: kg m^2, description: "yaw inertia, whole car"}
  I_xs: {value: 500, unit: kg m^2, description: "sprung mass's roll inertia about its CoG"}
  I_ys: {value: 2000, unit: kg m^2, description: "sprung mass's pitch inertia about its CoG"}
  a: 1.2         # centre of gravity to front axle [m]
  b: 1.5         # centre of gravity to rear axle [m]
  L: a + b
  t_f: 1.55      # front track [m]
  t_r: 1.53      # rear track [m]
  h_cg: 0.55     # whole car's CoG height [m]
  h_u: 0.30      # unsprung CoG height (wheel centres) [m]
  h_rc_f: 0.05   # front roll centre height (double wishbone) [m]
  h_rc_r: 0.12   # rear roll centre height [m]
  h_cs: (m*h_cg - m_u*h_u)/m_s          # sprung CoG height [m]
  h_ra: (h_rc_f*b + h_rc_r*a)/L         # roll axis height under the CoG [m]
  h_s: h_cs - h_ra                      # sprung CoG above the roll axis [m]
  h_pc: 0.10     # pitch centre height (one for braking and driving, both axles; assumed) [m]
  h_p: h_cs - h_pc                      # sprung CoG above the pitch axis [m]
  m_sf: m_s*b/L                         # sprung mass on the front axle [kg]
  m_sr: m_s*a/L
  m_uf: m_u*b/L                         # unsprung mass, front axle [kg]
  m_ur: m_u*a/L
  I_x: I_xs + m_s*h_s**2                # roll inertia about the roll axis [kg m^2]
  J_roll: I_xs + m_s*m_u/m*h_s**2       # roll inertia about the whole car's CoG [kg m^2]
  J_pitch: I_ys + m_s*m_u/m*h_p**2      # pitch inertia about the whole car's CoG [kg m^2]
  g: 9.81
  k_f: {value: 59000, unit: N/m, description: "front spring rate, at the spring"}
  k_r: {value: 30000, unit: N/m, description: "rear spring rate"}
  MR_f: 0.65     # front motion ratio: spring travel / wheel travel
  MR_r: 0.85     # rear
  c_f: {value: 4700, unit: N s/m, description: "front damper, at the damper"}
  c_r: {value: 2800, unit: N s/m, description: "rear damper"}
  k_bar_f: {value: 1600, unit: N m/rad, description: "front anti-roll bar, torsion"}
  k_bar_r: {value: 300, unit: N m/rad, description: "rear anti-roll bar"}
  MR_arb_f: 0.6  # drop link travel / wheel travel, front
  MR_arb_r: 0.7
  l_arb_f: 0.25  # bar arm [m]
  l_arb_r: 0.22
  g_f: MR_arb_f/l_arb_f                 # bar twist per wheel travel [rad/m]
  g_r: MR_arb_r/l_arb_r
  k_wf: k_f*MR_f**2                     # wheel rates [N/m]
  k_wr: k_r*MR_r**2
  c_wf: c_f*MR_f**2                     # wheel damping [N s/m]
  c_wr: c_r*MR_r**2
  K_arb_f: k_bar_f*g_f**2*t_f**2        # bars' roll stiffness [N m/rad]
  K_arb_r: k_bar_r*g_r**2*t_r**2
  K_phi_f: k_wf*t_f**2/2 + K_arb_f      # axle roll stiffness [N m/rad]
  K_phi_r: k_wr*t_r**2/2 + K_arb_r
  C_phi_f: c_wf*t_f**2/2                # axle roll damping [N m s/rad]
  C_phi_r: c_wr*t_r**2/2
  B_f: 9.0       # magic formula, lateral: stiffness factor, front tyres [1/rad]
  B_r: 11.0      # rear
  C: 1.3         # shape factor
  D: 1.0         # peak friction coefficient at the nominal load
  E: 0.0         # curvature factor
  p_dz: -0.2     # load sensitivity of the friction: D (1 + p_dz (F_z - F_z0) / F_z0), assumed
  c_gamma: 0.1   # camber stiffness over cornering stiffness (docs/tyres.md)
  sigma: 0.5     # lateral relaxation length [m]
  F_zs_f: m*g*b/L/2                     # static corner loads [N]
  F_zs_r: m*g*a/L/2
  F_z0_f: F_zs_f                        # nominal loads: the static ones [N]
  F_z0_r: F_zs_r
  i_s: 16        # steering ratio: steering-wheel angle / road-wheel angle
  k_col: {value: 60, unit: N m/rad, description: "column and rack compliance, at the steering wheel"}
  J_kp: {value: 2.0, unit: kg m^2, description: "front wheels' and rack's steer inertia, at the road wheels"}
  c_kp: {value: 200, unit: N m s/rad, description: "steer damping, at the road wheels"}
  t_m: 0.03      # mechanical trail [m]
  u_ref: 20.0    # speed held [m/s]
  k_u: 5.0       # speed controller, proportional [1/s]
  k_ui: 2.0      # integral [1/s^2]
  sw_step: 0.5   # steering-wheel step [rad] (about 29 deg)
  t_step: 0.5    # [s] the step starts
  t_ramp: 0.15   # [s] its half-cosine rise
  a_brake: 0.0   # deceleration the brakes apply from t_brake [m/s^2] (0: none)
  t_brake: 100.0 # [s] the drive is cut and the brakes come on
  t_brake_rise: 0.15   # [s] the brake force's linear rise
tables:
  camber_f: {x: [-0.08, -0.04, -0.02, 0.02, 0.04, 0.08], values: [3.6, 1.9, 1.0, -1.0, -2.05, -4.4]}    # [deg] over travel [m]
  camber_r: {x: [-0.08, -0.04, -0.02, 0.02, 0.04, 0.08], values: [2.5, 1.35, 0.7, -0.7, -1.45, -3.1]}   # -0.35 deg / 10 mm
  toe_f: {x: [-0.08, 0.08], values: [0, 0]}   # toe-in [deg] over travel [m]: none
  toe_r: {x: [-0.08, 0.08], values: [0, 0]}
  track_f: {x: [-0.08, 0.08], values: [0, 0]}   # track change beyond the roll centre's [m] over travel [m]: none
  track_r: {x: [-0.08, 0.08], values: [0, 0]}
signals:
  delta_sw: "sw_step*(0 if t < t_step else (1 if t > t_step + t_ramp else 0.5 - 0.5*cos(pi*(t - t_step)/t_ramp)))"
  sw_rate: "sw_step*pi/(2*t_ramp)*sin(pi*(t - t_step)/t_ramp) if t_step <= t <= t_step + t_ramp else 0"
  delta: (delta_sw - column_spring.q)/i_s              # front wheels' steering angle [rad]
  delta_fl: delta - toe_f(travel_fl)*pi/180            # each wheel's, with its toe [rad]
  delta_fr: delta + toe_f(travel_fr)*pi/180
  delta_rl: -toe_r(travel_rl)*pi/180
  delta_rr: toe_r(travel_rr)*pi/180
  steer_rate: steer.f                                  # delta' [rad/s]
  yaw_rate: yaw.f                                      # r [rad/s]
  speed: forward.f                                     # U, the whole car's CoG [m/s]
  base_speed: base.f                                   # u, the base (the pitch axis) [m/s]
  lateral_speed: axis.f                                # v, the roll axis [m/s]
  cg_lateral_speed: lateral.f                          # w, the whole car's CoG [m/s]
  roll_rate: roll.f                                    # phi' [rad/s]
  roll_angle: {der: roll_rate}                         # phi [rad]
  pitch_rate: pitch.f                                  # theta' (nose up > 0) [rad/s]
  pitch_angle: {der: pitch_rate}                       # theta [rad]
  heave_rate: heave.f                                  # z' of the sprung CoG (up > 0) [m/s]
  heave_position: {der: heave_rate}                    # z, from the static position [m]
  speed_error: {der: u_ref - speed}
  lateral_acceleration: lateral_mass.e/m + speed*yaw_rate    # of the whole car's CoG [m/s^2]
  roll_acceleration: roll_inertia.e/J_roll                   # phi'' [rad/s^2]
  base_acceleration: lateral_acceleration + m_s*h_s/m*roll_acceleration      # a_u = v' + u r
  sprung_acceleration: base_acceleration - h_s*roll_acceleration             # a_s
  transfer_f: (m_sf*sprung_acceleration*h_rc_f + m_uf*base_acceleration*h_u)/t_f   # geometric + unsprung [N]
  transfer_r: (m_sr*sprung_acceleration*h_rc_r + m_ur*base_acceleration*h_u)/t_r
  longitudinal_acceleration: mass_u.e/m - yaw_rate*cg_lateral_speed          # of the whole car's CoG, body x [m/s^2]
  pitch_acceleration: pitch_inertia.e/J_pitch                                # theta'' [rad/s^2]
  base_longitudinal_acceleration: longitudinal_acceleration + m_s*h_p/m*pitch_acceleration
  sprung_longitudinal_acceleration: base_longitudinal_acceleration - h_p*pitch_acceleration
  pitch_transfer: (m_s*sprung_longitudinal_acceleration*h_pc + m_u*base_longitudinal_acceleration*h_u)/(2*L)   # per wheel, off the front [N]
  travel_fl: spring_fl.q/MR_f                          # wheel travel, bump > 0 [m]
  scrub_fl: (track_f(travel_fl + 1e-4) - track_f(travel_fl - 1e-4))/2e-4   # the track change's slope [m/m]
  travel_fr: spring_fr.q/MR_f
  scrub_fr: (track_f(travel_fr + 1e-4) - track_f(travel_fr - 1e-4))/2e-4
  travel_rl: spring_rl.q/MR_r
  scrub_rl: (track_r(travel_rl + 1e-4) - track_r(travel_rl - 1e-4))/2e-4
  travel_rr: spring_rr.q/MR_r
  scrub_rr: (track_r(travel_rr + 1e-4) - track_r(travel_rr - 1e-4))/2e-4
  wheel_force_fl: cos(delta_fl)*scrub_fl*deflection_fl.e + MR_f*(spring_fl.e + damper_fl.e) - g_f*bar_f.e    # spring, damper, bar and the links' jacking [N]
  wheel_force_fr: -cos(delta_fr)*scrub_fr*deflection_fr.e + MR_f*(spring_fr.e + damper_fr.e) + g_f*bar_f.e
  wheel_force_rl: cos(delta_rl)*scrub_rl*deflection_rl.e + MR_r*(spring_rl.e + damper_rl.e) - g_r*bar_r.e
  wheel_force_rr: -cos(delta_rr)*scrub_rr*deflection_rr.e + MR_r*(spring_rr.e + damper_rr.e) + g_r*bar_r.e
  load_fl: max(F_zs_f + wheel_force_fl - transfer_f - pitch_transfer, 0)   # F_z [N]
  load_fr: max(F_zs_f + wheel_force_fr + transfer_f - pitch_transfer, 0)
  load_rl: max(F_zs_r + wheel_force_rl - transfer_r + pitch_transfer, 0)
  load_rr: max(F_zs_r + wheel_force_rr + transfer_r + pitch_transfer, 0)
  lean_fl: -roll_angle + camber_f(travel_fl)*pi/180     # wheel's top towards +y [rad]
  lean_fr: -roll_angle - camber_f(travel_fr)*pi/180
  lean_rl: -roll_angle + camber_r(travel_rl)*pi/180
  lean_rr: -roll_angle - camber_r(travel_rr)*pi/180
  slip_fl: deflection_fl.q/sigma - c_gamma*lean_fl      # alpha_g [rad]
  slip_fr: deflection_fr.q/sigma - c_gamma*lean_fr
  slip_rl: deflection_rl.q/sigma - c_gamma*lean_rl
  slip_rr: deflection_rr.q/sigma - c_gamma*lean_rr
  mu_fl: D*(1 + p_dz*(load_fl - F_z0_f)/F_z0_f)
  mu_fr: D*(1 + p_dz*(load_fr - F_z0_f)/F_z0_f)
  mu_rl: D*(1 + p_dz*(load_rl - F_z0_r)/F_z0_r)
  mu_rr: D*(1 + p_dz*(load_rr - F_z0_r)/F_z0_r)
  rolling_speed_fl: abs(cos(delta_fl)*(base_speed - (t_f/2)*yaw_rate) + sin(delta_fl)*(lateral_speed + a*yaw_rate))
  rolling_speed_fr: abs(cos(delta_fr)*(base_speed + (t_f/2)*yaw_rate) + sin(delta_fr)*(lateral_speed + a*yaw_rate))
  rolling_speed_rl: abs(cos(delta_rl)*(base_speed - (t_r/2)*yaw_rate) + sin(delta_rl)*(lateral_speed - b*yaw_rate))
  rolling_speed_rr: abs(cos(delta_rr)*(base_speed + (t_r/2)*yaw_rate) + sin(delta_rr)*(lateral_speed - b*yaw_rate))
  front_lateral_force: -(cos(delta_fl)*deflection_fl.e + cos(delta_fr)*deflection_fr.e)   # F_yf, body axes [N]
  rear_lateral_force: -(cos(delta_rl)*deflection_rl.e + cos(delta_rr)*deflection_rr.e)
elements:
  forward:  {type: '1'}                  # u
  lateral:  {type: '1'}                  # w: the whole car's CoG
  axis_sum: {type: '0'}                  # v = w + (m_s h_s / m) phi': the force on the roll axis
  axis:     {type: '1'}                  # v: the roll axis, where the tyres push
  yaw:      {type: '1'}                  # r
  roll:     {type: '1'}                  # phi'
  mass_u:   {type: I, inertia: m, p0: m*u_ref}
  lateral_mass: {type: I, inertia: m}
  yaw_inertia:  {type: I, inertia: J_z}
  roll_inertia: {type: I, inertia: J_roll}
  turning:  {type: MGY, ratio: -m*yaw.f}  # the Euler coupling of the turning axes
  base_sum: {type: '0'}                  # u = U + (m_s h_p / m) theta': the force on the pitch axis
  base:     {type: '1'}                  # u: the base, where the tyres and the drive push
  pitch:    {type: '1'}                  # theta'
  heave:    {type: '1'}                  # z'
  pitch_inertia: {type: I, inertia: J_pitch}
  heave_mass: {type: I, inertia: m_s}
  pitch_lever: {type: TF, ratio: m_s*h_p/m}                  # theta' -> its share of u
  pitch_sink: {type: MTF, ratio: -h_p*pitch_angle}           # theta' -> the sprung CoG's z'
  drive:    {type: MSe, effort: "m*(k_u*(u_ref - speed) + k_ui*speed_error) if t < t_brake else -m*a_brake*min((t - t_brake)/t_brake_rise, 1)"}    # [N]
  roll_lever: {type: TF, ratio: m_s*h_s/m}                   # phi' -> its share of v
  sink:     {type: MTF, ratio: -h_s*roll_angle}              # phi' -> the sprung CoG's z'
  height_sum: {type: '0'}                                  # the sprung CoG's z' from roll and pitch
  height:   {type: '1'}                                      # z' of the sprung CoG
  weight:   {type: Se, effort: -m_s*g}
  # corners: roll -> wheel travel -> spring travel (motion ratio) -> spring, damper
  lever_fl: {type: TF, ratio: -t_f/2}
  heave_fl: {type: TF, ratio: -1}
  pitch_fl: {type: TF, ratio: -a}
  corner_fl: {type: '0'}                # travel = -(z + x theta + y phi)
  travel_fl_j: {type: '1'}
  mr_fl:    {type: TF, ratio: MR_f}
  strut_fl: {type: '1'}
  spring_fl: {type: C, stiffness: k_f}
  damper_fl: {type: R, resistance: c_f}
  lever_fr: {type: TF, ratio: t_f/2}
  heave_fr: {type: TF, ratio: -1}
  pitch_fr: {type: TF, ratio: -a}
  corner_fr: {type: '0'}                # travel = -(z + x theta + y phi)
  travel_fr_j: {type: '1'}
  mr_fr:    {type: TF, ratio: MR_f}
  strut_fr: {type: '1'}
  spring_fr: {type: C, stiffness: k_f}
  damper_fr: {type: R, resistance: c_f}
  lever_rl: {type: TF, ratio: -t_r/2}
  heave_rl: {type: TF, ratio: -1}
  pitch_rl: {type: TF, ratio: b}
  corner_rl: {type: '0'}                # travel = -(z + x theta + y phi)
  travel_rl_j: {type: '1'}
  mr_rl:    {type: TF, ratio: MR_r}
  strut_rl: {type: '1'}
  spring_rl: {type: C, stiffness: k_r}
  damper_rl: {type: R, resistance: c_r}
  lever_rr: {type: TF, ratio: t_r/2}
  heave_rr: {type: TF, ratio: -1}
  pitch_rr: {type: TF, ratio: b}
  corner_rr: {type: '0'}                # travel = -(z + x theta + y phi)
  travel_rr_j: {type: '1'}
  mr_rr:    {type: TF, ratio: MR_r}
  strut_rr: {type: '1'}
  spring_rr: {type: C, stiffness: k_r}
  damper_rr: {type: R, resistance: c_r}
  # anti-roll bars: twist g (z_right - z_left)
  arb_fl:   {type: TF, ratio: -g_f}
  arb_fr:   {type: TF, ratio: g_f}
  twist_f:  {type: '0'}
  bar_f:    {type: C, stiffness: k_bar_f}
  arb_rl:   {type: TF, ratio: -g_r}
  arb_rr:   {type: TF, ratio: g_r}
  twist_r:  {type: '0'}
  bar_r:    {type: C, stiffness: k_bar_r}
  # steering: steering wheel -> column compliance -> rack -> steer axis
  steering_wheel: {type: Sf, flow: sw_rate}
  column:   {type: '0'}
  column_spring: {type: C, stiffness: k_col}
  rack:     {type: TF, ratio: 1/i_s}
  steer:    {type: '1'}                  # delta'
  steer_inertia: {type: I, inertia: J_kp}
  steer_damping: {type: R, resistance: c_kp}
  trail_fl: {type: TF, ratio: -t_m}
  trail_fr: {type: TF, ratio: -t_m}
  # tyres (examples/planar_car.yaml's, with camber and load sensitivity)
  steer_u_fl: {type: MTF, ratio: -sin(delta_fl)}
  steer_v_fl: {type: MTF, ratio: cos(delta_fl)}
  steer_r_fl: {type: MTF, ratio: a*cos(delta_fl) + (t_f/2)*sin(delta_fl)}
  contact_fl: {type: '0'}
  scrub_mtf_fl: {type: MTF, ratio: cos(delta_fl)*scrub_fl}   # travel -> the patch's outward scrub
  deflection_fl: {type: C, effort: "load_fl*mu_fl*sin(C*atan(B_f*slip_fl - E*(B_f*slip_fl - atan(B_f*slip_fl))))"}
  sliding_fl: {type: R, flow: "rolling_speed_fl*deflection_fl.q/sigma"}
  steer_u_fr: {type: MTF, ratio: -sin(delta_fr)}
  steer_v_fr: {type: MTF, ratio: cos(delta_fr)}
  steer_r_fr: {type: MTF, ratio: a*cos(delta_fr) - (t_f/2)*sin(delta_fr)}
  contact_fr: {type: '0'}
  scrub_mtf_fr: {type: MTF, ratio: -cos(delta_fr)*scrub_fr}
  deflection_fr: {type: C, effort: "load_fr*mu_fr*sin(C*atan(B_f*slip_fr - E*(B_f*slip_fr - atan(B_f*slip_fr))))"}
  sliding_fr: {type: R, flow: "rolling_speed_fr*deflection_fr.q/sigma"}
  steer_u_rl: {type: MTF, ratio: -sin(delta_rl)}
  steer_v_rl: {type: MTF, ratio: cos(delta_rl)}
  steer_r_rl: {type: MTF, ratio: -b*cos(delta_rl) + (t_r/2)*sin(delta_rl)}
  contact_rl: {type: '0'}
  scrub_mtf_rl: {type: MTF, ratio: cos(delta_rl)*scrub_rl}
  deflection_rl: {type: C, effort: "load_rl*mu_rl*sin(C*atan(B_r*slip_rl - E*(B_r*slip_rl - atan(B_r*slip_rl))))"}
  sliding_rl: {type: R, flow: "rolling_speed_rl*deflection_rl.q/sigma"}
  steer_u_rr: {type: MTF, ratio: -sin(delta_rr)}
  steer_v_rr: {type: MTF, ratio: cos(delta_rr)}
  steer_r_rr: {type: MTF, ratio: -b*cos(delta_rr) - (t_r/2)*sin(delta_rr)}
  contact_rr: {type: '0'}
  scrub_mtf_rr: {type: MTF, ratio: -cos(delta_rr)*scrub_rr}
  deflection_rr: {type: C, effort: "load_rr*mu_rr*sin(C*atan(B_r*slip_rr - E*(B_r*slip_rr - atan(B_r*slip_rr))))"}
  sliding_rr: {type: R, flow: "rolling_speed_rr*deflection_rr.q/sigma"}
bonds:            # [tail, head]: positive power flows from tail to head
  - [forward, mass_u]
  - [lateral, lateral_mass]
  - [yaw, yaw_inertia]
  - [roll, roll_inertia]
  - [forward, turning]
  - [turning, lateral]
  - [forward, base_sum]
  - [pitch, pitch_lever]
  - [pitch_lever, base_sum]
  - [base_sum, base]
  - [drive, base]
  - [pitch, pitch_inertia]
  - [heave, heave_mass]
  - [pitch, pitch_sink]
  - [pitch_sink, height_sum]
  - [lateral, axis_sum]
  - [roll, roll_lever]
  - [roll_lever, axis_sum]
  - [axis_sum, axis]
  - [roll, sink]
  - [sink, height_sum]
  - [height_sum, height]
  - [weight, height]
  - [roll, lever_fl]
  - [lever_fl, corner_fl]
  - [heave, heave_fl]
  - [heave_fl, corner_fl]
  - [pitch, pitch_fl]
  - [pitch_fl, corner_fl]
  - [corner_fl, travel_fl_j]
  - [travel_fl_j, mr_fl]
  - [mr_fl, strut_fl]
  - [strut_fl, spring_fl]
  - [strut_fl, damper_fl]
  - [roll, lever_fr]
  - [lever_fr, corner_fr]
  - [heave, heave_fr]
  - [heave_fr, corner_fr]
  - [pitch, pitch_fr]
  - [pitch_fr, corner_fr]
  - [corner_fr, travel_fr_j]
  - [travel_fr_j, mr_fr]
  - [mr_fr, strut_fr]
  - [strut_fr, spring_fr]
  - [strut_fr, damper_fr]
  - [roll, lever_rl]
  - [lever_rl, corner_rl]
  - [heave, heave_rl]
  - [heave_rl, corner_rl]
  - [pitch, pitch_rl]
  - [pitch_rl, corner_rl]
  - [corner_rl, travel_rl_j]
  - [travel_rl_j, mr_rl]
  - [mr_rl, strut_rl]
  - [strut_rl, spring_rl]
  - [strut_rl, damper_rl]
  - [roll, lever_rr]
  - [lever_rr, corner_rr]
  - [heave, heave_rr]
  - [heave_rr, corner_rr]
  - [pitch, pitch_rr]
  - [pitch_rr, corner_rr]
  - [corner_rr, travel_rr_j]
  - [travel_rr_j, mr_rr]
  - [mr_rr, strut_rr]
  - [strut_rr, spring_rr]
  - [strut_rr, damper_rr]
  - [travel_fl_j, arb_fl]
  - [arb_fl, twist_f]
  - [travel_fr_j, arb_fr]
  - [arb_fr, twist_f]
  - [twist_f, bar_f]
  - [travel_rl_j, arb_rl]
  - [arb_rl, twist_r]
  - [travel_rr_j, arb_rr]
  - [arb_rr, twist_r]
  - [twist_r, bar_r]
  - [steering_wheel, column]
  - [column, column_spring]
  - [column, rack]
  - [rack, steer]
  - [steer, steer_inertia]
  - [steer, steer_damping]
  - [base, steer_u_fl]
  - [steer_u_fl, contact_fl]
  - [axis, steer_v_fl]
  - [steer_v_fl, contact_fl]
  - [yaw, steer_r_fl]
  - [steer_r_fl, contact_fl]
  - [steer, trail_fl]
  - [trail_fl, contact_fl]
  - [travel_fl_j, scrub_mtf_fl]
  - [scrub_mtf_fl, contact_fl]
  - [contact_fl, deflection_fl]
  - [contact_fl, sliding_fl]
  - [base, steer_u_fr]
  - [steer_u_fr, contact_fr]
  - [axis, steer_v_fr]
  - [steer_v_fr, contact_fr]
  - [yaw, steer_r_fr]
  - [steer_r_fr, contact_fr]
  - [steer, trail_fr]
  - [trail_fr, contact_fr]
  - [travel_fr_j, scrub_mtf_fr]
  - [scrub_mtf_fr, contact_fr]
  - [contact_fr, deflection_fr]
  - [contact_fr, sliding_fr]
  - [base, steer_u_rl]
  - [steer_u_rl, contact_rl]
  - [axis, steer_v_rl]
  - [steer_v_rl, contact_rl]
  - [yaw, steer_r_rl]
  - [steer_r_rl, contact_rl]
  - [travel_rl_j, scrub_mtf_rl]
  - [scrub_mtf_rl, contact_rl]
  - [contact_rl, deflection_rl]
  - [contact_rl, sliding_rl]
  - [base, steer_u_rr]
  - [steer_u_rr, contact_rr]
  - [axis, steer_v_rr]
  - [steer_v_rr, contact_rr]
  - [yaw, steer_r_rr]
  - [steer_r_rr, contact_rr]
  - [travel_rr_j, scrub_mtf_rr]
  - [scrub_mtf_rr, contact_rr]
  - [contact_rr, deflection_rr]
  - [contact_rr, sliding_rr]
simulation: {t_end: 6, method: rk4, dt: 0.001, output_dt: 0.01}
