# The hatch-turbo on the handling car's chassis (issue 19's integration; docs/hatch-turbo-handling.md).
# The powertrain of src/powerbond/vehicles/hatch_turbo.yaml (base sedan_manual.yaml), part for part
# from the library with the hatch's values: the 1.8 L turbocharged engine (lib:engine_turbo), the dry
# clutch (lib:clutch), the five-speed manual (lib:gearbox_manual), the final drive (lib:final_drive,
# R_FD 3.65), the driven front wheels (lib:wheel, r_w 0.316 m, T_b_max 1600 N m) and seed 002's
# launch driver (lib:driver_manual, upshift at 6900 rpm). The front tyres are lib:tyre_combined
# (longitudinal and lateral slip, the friction circle), each on the wheel's own axes: its road port
# takes the wheel centre's speed along the wheel, u_w = cos(delta)(u -+ t_f r/2) + sin(delta)(v + a r)
# (MTFs from u, v, r into a 0-junction: the flows add, the tyre's F_x goes back through the same
# ratios), its side port the handling car's contact-patch lateral velocity (with the steer axis's
# trail), its hub held by a zero-flow source (no wheel hop: the chassis gives normal_load).
# The chassis is examples/handling_car.yaml's, copied: forward and lateral velocities u, v, yaw r,
# the sprung mass's roll phi about the roll axis and its heave z and pitch theta about the pitch
# centre (the base u = U + (m_s h_p / m) theta' where the tyres push, U the whole car's CoG), corner
# springs and dampers through motion ratios, anti-roll bars, camber over wheel travel, the steering
# rack with its compliant column; the rear tyres are its lateral-only magic-formula tyres
# (free-rolling: no longitudinal slip), their rolling resistance on u, and the track change tables
# (the links' scrub and jacking; the front tyres' F_y is tyre_combined's effort at its side port).
# What differs from the handling car: the mass and its distribution are the hatch's (1400 kg,
# 60 % front, body_pitch.yaml's L 2.60 m and h 0.55 m), the speed controller's force is gone (the
# tyres drive u), the hatch's drag acts on U (at the CoG: it pitches nothing about it), the
# non-driven wheels' inertia J_nd / r_w^2 is on U (m_eq), and the longitudinal geometric and
# unsprung transfer takes the accelerations of the ground's force alone,
#   a_ux = F_ground / m + (m_s h_p / m) theta'',  a_sx = a_ux - h_p theta'',  F_ground = m a_x + F_drag
# (the ground force from the inertia's effort), so that the drag moves no load. Both geometric
# transfers (lateral and longitudinal) are lagged by tau_y: an algebraic loop with the tyres'
# forces otherwise.
# Camber: tyre_combined's slip is alpha' + c_gamma gamma, the handling car's q/sigma - c_gamma lean,
# so each front tyre's camber signal is -lean. Front tyres: the handling car's front lateral B 9,
# C 1.3, E 0 (tyre_combined's C_y), no load sensitivity (tyre_combined's mu is a parameter); the
# longitudinal set is tyre_combined's (= tyre_magic.yaml's: B 10, C 1.9, E 0.97, mu 1).
# Steering: steer_mode 0 (the default) is the straight launch, the steering wheel held at 0;
# steer_mode 1 a steady-state circle: the steering wheel to sw_circle (half-cosine over t_ramp from
# t_steer) and the throttle a P controller holding u_circle (in first gear: below the upshift).
# Toe over travel (bump steer) as the handling car has it: the tables toe_f, toe_r (toe-in [deg] over
# travel [m]) steer each wheel, delta_fl = delta - toe_f(z), delta_fr = delta + toe_f(z), delta_rl =
# -toe_r(z), delta_rr = toe_r(z), each contact patch's velocity and force in its own wheel's axes
# (the rear wheels' too: MTFs from u, v, r); shipped at zero (no bump steer).
# Chassis values not from the hatch are the handling car's (assumed; m_u, J_z, I_xs scaled to 1400 kg).
name: hatch_turbo_handling
parameters:
  # chassis (the handling car's, with the hatch's mass, distribution and height)
  m_s: {value: 1255, unit: kg, description: "sprung mass"}
  m_u: {value: 145, unit: kg, description: "unsprung mass, four corners (the hatch: m = 1400 kg)"}
  m: m_s + m_u
  J_z: {value: 2250, unit: kg m^2, description: "yaw inertia, whole car (assumed)"}
  I_xs: {value: 450, unit: kg m^2, description: "sprung mass's roll inertia about its CoG (assumed)"}
  I_ys: {value: 1870, unit: kg m^2, description: "sprung mass's pitch inertia about its CoG (assumed: the handling car's, scaled)"}
  L: 2.60        # wheelbase [m] (body_pitch.yaml)
  a: 0.40*L      # centre of gravity to front axle [m]: 60 % of the weight on the front (the hatch's s_nd 0.40)
  b: L - a       # to the rear axle [m]
  t_f: 1.55      # front track [m]
  t_r: 1.53      # rear track [m]
  h_cg: 0.55     # whole car's CoG height [m] (body_pitch.yaml's h)
  h_u: 0.30      # unsprung CoG height (wheel centres) [m]
  h_rc_f: 0.05   # front roll centre height [m]
  h_rc_r: 0.12   # rear roll centre height [m]
  h_cs: (m*h_cg - m_u*h_u)/m_s          # sprung CoG height [m]
  h_ra: (h_rc_f*b + h_rc_r*a)/L         # roll axis height under the CoG [m]
  h_s: h_cs - h_ra                      # sprung CoG above the roll axis [m]
  h_pc: 0.10     # pitch centre height (the handling car's) [m]
  h_p: h_cs - h_pc                      # sprung CoG above the pitch axis [m]
  m_sf: m_s*b/L
  m_sr: m_s*a/L
  m_uf: m_u*b/L
  m_ur: m_u*a/L
  I_x: I_xs + m_s*h_s**2
  J_roll: I_xs + m_s*m_u/m*h_s**2
  J_pitch: I_ys + m_s*m_u/m*h_p**2
  g: 9.81
  k_f: {value: 59000, unit: N/m, description: "front spring rate, at the spring"}
  k_r: {value: 30000, unit: N/m, description: "rear spring rate"}
  MR_f: 0.65
  MR_r: 0.85
  c_f: {value: 4700, unit: N s/m, description: "front damper, at the damper"}
  c_r: {value: 2800, unit: N s/m, description: "rear damper"}
  k_bar_f: {value: 1600, unit: N m/rad, description: "front anti-roll bar, torsion"}
  k_bar_r: {value: 300, unit: N m/rad, description: "rear anti-roll bar"}
  MR_arb_f: 0.6
  MR_arb_r: 0.7
  l_arb_f: 0.25
  l_arb_r: 0.22
  g_f: MR_arb_f/l_arb_f
  g_r: MR_arb_r/l_arb_r
  k_wf: k_f*MR_f**2
  k_wr: k_r*MR_r**2
  c_wf: c_f*MR_f**2
  c_wr: c_r*MR_r**2
  K_arb_f: k_bar_f*g_f**2*t_f**2
  K_arb_r: k_bar_r*g_r**2*t_r**2
  K_phi_f: k_wf*t_f**2/2 + K_arb_f
  K_phi_r: k_wr*t_r**2/2 + K_arb_r
  C_phi_f: c_wf*t_f**2/2
  C_phi_r: c_wr*t_r**2/2
  # rear tyres (the handling car's lateral magic formula with load sensitivity)
  B_r: 11.0
  C: 1.3
  D: 1.0
  E: 0.0
  p_dz: -0.2
  c_gamma: 0.1
  camber_0f: -0.5 # front wheels' static camber [deg] (top inward < 0; typical; keeps tyre_combined's slip vector off 0)
  sigma: 0.5
  F_zs_f: m*g*b/L/2                     # static corner loads [N]
  F_zs_r: m*g*a/L/2
  F_z0_r: F_zs_r
  # road load (the hatch's body: hatch_turbo.yaml, body_pitch.yaml)
  C_d: 0.32
  A_f: 2.2
  rho_a: 1.2
  C_rr: 0.010    # rear tyres' rolling resistance coefficient
  v_rr: 0.1      # [m/s]
  J_nd: 1.6      # non-driven (rear) wheels [kg m^2]
  r_w: 0.316     # [m]
  m_eq: m + J_nd/r_w**2                 # on u: the car plus the rear wheels' rotation [kg]
  # steering (the handling car's rack and column)
  i_s: 16
  k_col: {value: 60, unit: N m/rad, description: "column and rack compliance, at the steering wheel"}
  J_kp: {value: 2.0, unit: kg m^2, description: "front wheels' and rack's steer inertia"}
  c_kp: {value: 200, unit: N m s/rad, description: "steer damping"}
  t_m: 0.03
  # the steering input: 0 the launch (straight), 1 a steady-state circle
  steer_mode: 0
  sw_circle: 0.5   # steering-wheel angle in the circle [rad] (about 29 deg)
  t_steer: 4.0     # [s] the steering wheel starts to turn
  t_ramp: 0.5      # [s] its half-cosine rise
  u_circle: 14.0   # speed held in the circle [m/s] (50 km/h, first gear)
  k_circle: 0.5    # the throttle's P gain [s/m]
  tau_y: 0.01      # the geometric and unsprung transfers' lag [s] (breaks the algebraic loop)
tables:
  camber_f: {x: [-0.08, -0.04, -0.02, 0.02, 0.04, 0.08], values: [3.6, 1.9, 1.0, -1.0, -2.05, -4.4]}
  camber_r: {x: [-0.08, -0.04, -0.02, 0.02, 0.04, 0.08], values: [2.5, 1.35, 0.7, -0.7, -1.45, -3.1]}
  toe_f: {x: [-0.08, 0.08], values: [0, 0]}   # toe-in [deg] over travel [m]: none (the handling car's)
  toe_r: {x: [-0.08, 0.08], values: [0, 0]}
  track_f: {x: [-0.08, 0.08], values: [0, 0]}   # track change beyond the roll centre's [m] over travel [m]: none (the handling car's)
  track_r: {x: [-0.08, 0.08], values: [0, 0]}
signals:
  # what the vehicle command reports (sedan_manual.yaml's names)
  vehicle_speed: forward.f
  engine_speed: engine.w
  gear: gearbox.gear
  fuel_rate: engine.fuel_rate
  fuel_used: engine.fuel_used
  distance: {der: forward.f}
  manifold_pressure: engine.manifold_pressure
  boost_pressure: engine.boost_pressure
  turbo_speed: engine.turbo_speed
  throttle: driver.throttle
  brake: driver.brake
  clutch: driver.clutch
  clutch_slip: converter.clutch_slip.f
  # steering
  sw_shape: "0 if t < t_steer else (1 if t > t_steer + t_ramp else 0.5 - 0.5*cos(pi*(t - t_steer)/t_ramp))"
  delta_sw: steer_mode*sw_circle*sw_shape
  sw_rate: "steer_mode*sw_circle*pi/(2*t_ramp)*sin(pi*(t - t_steer)/t_ramp) if t_steer <= t <= t_steer + t_ramp else 0"
  delta: (delta_sw - column_spring.q)/i_s
  delta_fl: delta - toe_f(travel_fl)*pi/180            # each wheel's, with its toe [rad]
  delta_fr: delta + toe_f(travel_fr)*pi/180
  delta_rl: -toe_r(travel_rl)*pi/180
  delta_rr: toe_r(travel_rr)*pi/180
  circle_throttle: "(1 if t >= driver.t_launch else 0)*clamp(k_circle*(u_circle - speed), 0, 1)"
  yaw_rate: yaw.f
  speed: forward.f
  base_speed: base.f                                   # u, the base (the pitch axis) [m/s]
  lateral_speed: axis.f
  cg_lateral_speed: lateral.f
  roll_rate: roll.f
  roll_angle: {der: roll_rate}
  lateral_acceleration: lateral_mass.e/m + speed*yaw_rate
  roll_acceleration: roll_inertia.e/J_roll
  base_acceleration: lateral_acceleration + m_s*h_s/m*roll_acceleration
  sprung_acceleration: base_acceleration - h_s*roll_acceleration
  transfer_f_now: (m_sf*sprung_acceleration*h_rc_f + m_uf*base_acceleration*h_u)/t_f   # the handling car's [N]
  transfer_r_now: (m_sr*sprung_acceleration*h_rc_r + m_ur*base_acceleration*h_u)/t_r
  transfer_f: {der: (transfer_f_now - transfer_f)/tau_y}     # lagged: no algebraic loop with the tyres
  transfer_r: {der: (transfer_r_now - transfer_r)/tau_y}
  ground_force: mass_u.e - m*yaw_rate*cg_lateral_speed + drag.e      # the ground's on the base: m a_x + F_drag [N]
  longitudinal_acceleration: (ground_force - drag.e)/m              # a_x [m/s^2]
  pitch_rate: pitch.f                                               # theta' (nose up > 0) [rad/s]
  pitch_angle: {der: pitch_rate}                                    # theta [rad]
  heave_rate: heave.f                                               # z' of the sprung CoG [m/s]
  heave_position: {der: heave_rate}                                 # z [m]
  pitch_acceleration: pitch_inertia.e/J_pitch
  base_ground_acceleration: ground_force/m + m_s*h_p/m*pitch_acceleration   # the base's, of the ground force alone
  sprung_ground_acceleration: base_ground_acceleration - h_p*pitch_acceleration
  pitch_transfer_now: (m_s*sprung_ground_acceleration*h_pc + m_u*base_ground_acceleration*h_u)/(2*L)
  pitch_transfer: {der: (pitch_transfer_now - pitch_transfer)/tau_y}   # per wheel, off the front [N]: lagged
  travel_fl: spring_fl.q/MR_f
  scrub_fl: (track_f(travel_fl + 1e-4) - track_f(travel_fl - 1e-4))/2e-4
  travel_fr: spring_fr.q/MR_f
  scrub_fr: (track_f(travel_fr + 1e-4) - track_f(travel_fr - 1e-4))/2e-4
  travel_rl: spring_rl.q/MR_r
  scrub_rl: (track_r(travel_rl + 1e-4) - track_r(travel_rl - 1e-4))/2e-4
  travel_rr: spring_rr.q/MR_r
  scrub_rr: (track_r(travel_rr + 1e-4) - track_r(travel_rr - 1e-4))/2e-4
  wheel_force_fl: cos(delta_fl)*scrub_fl*tyre_fl.F_y + MR_f*(spring_fl.e + damper_fl.e) - g_f*bar_f.e
  wheel_force_fr: -cos(delta_fr)*scrub_fr*tyre_fr.F_y + MR_f*(spring_fr.e + damper_fr.e) + g_f*bar_f.e
  wheel_force_rl: cos(delta_rl)*scrub_rl*deflection_rl.e + MR_r*(spring_rl.e + damper_rl.e) - g_r*bar_r.e
  wheel_force_rr: -cos(delta_rr)*scrub_rr*deflection_rr.e + MR_r*(spring_rr.e + damper_rr.e) + g_r*bar_r.e
  load_fl: max(F_zs_f - pitch_transfer + wheel_force_fl - transfer_f, 0)
  load_fr: max(F_zs_f - pitch_transfer + wheel_force_fr + transfer_f, 0)
  load_rl: max(F_zs_r + pitch_transfer + wheel_force_rl - transfer_r, 0)
  load_rr: max(F_zs_r + pitch_transfer + wheel_force_rr + transfer_r, 0)
  front_load: load_fl + load_fr
  rear_load: load_rl + load_rr
  lean_fl: -roll_angle + (camber_0f + camber_f(travel_fl))*pi/180    # with the static camber
  lean_fr: -roll_angle - (camber_0f + camber_f(travel_fr))*pi/180
  lean_rl: -roll_angle + camber_r(travel_rl)*pi/180
  lean_rr: -roll_angle - camber_r(travel_rr)*pi/180
  slip_rl: deflection_rl.q/sigma - c_gamma*lean_rl
  slip_rr: deflection_rr.q/sigma - c_gamma*lean_rr
  mu_rl: D*(1 + p_dz*(load_rl - F_z0_r)/F_z0_r)
  mu_rr: D*(1 + p_dz*(load_rr - F_z0_r)/F_z0_r)
  rolling_speed_rl: abs(cos(delta_rl)*(base_speed - (t_r/2)*yaw_rate) + sin(delta_rl)*(lateral_speed - b*yaw_rate))
  rolling_speed_rr: abs(cos(delta_rr)*(base_speed + (t_r/2)*yaw_rate) + sin(delta_rr)*(lateral_speed - b*yaw_rate))
  front_lateral_force: "-cos(delta_fl)*tyre_fl.F_y - cos(delta_fr)*tyre_fr.F_y - sin(delta_fl)*tyre_fl.F_x - sin(delta_fr)*tyre_fr.F_x"
  rear_lateral_force: -(cos(delta_rl)*deflection_rl.e + cos(delta_rr)*deflection_rr.e)
submodels:
  engine:      {file: lib:engine_turbo, signals: {throttle: driver.throttle}}
  converter:   {file: lib:clutch, signals: {clutch: driver.clutch}}
  gearbox:     {file: lib:gearbox_manual, signals: {gear_command: driver.gear_command}}
  final_drive: {file: lib:final_drive, parameters: {R_FD: 3.65}}
  wheel_fl:    {file: lib:wheel, parameters: {r_w: r_w, T_b_max: 1600}, signals: {brake: driver.brake}}
  wheel_fr:    {file: lib:wheel, parameters: {r_w: r_w, T_b_max: 1600}, signals: {brake: driver.brake}}
  tyre_fl:     {file: lib:tyre_combined, parameters: {B_y: 9.0, C_y: C, E_y: 0.0, c_gamma: c_gamma, sigma_y: sigma, F_z0: F_zs_f},
                signals: {normal_load: load_fl, camber: -lean_fl}}
  tyre_fr:     {file: lib:tyre_combined, parameters: {B_y: 9.0, C_y: C, E_y: 0.0, c_gamma: c_gamma, sigma_y: sigma, F_z0: F_zs_f},
                signals: {normal_load: load_fr, camber: -lean_fr}}
  driver:
    file: lib:driver_manual
    parameters: {w_shift: 722.6}
    signals: {engine_speed: engine.w,
              throttle_profile: "circle_throttle if steer_mode > 0.5 else (1 if t >= driver.t_launch else 0)"}
elements:
  forward:  {type: '1'}                  # u
  lateral:  {type: '1'}                  # w: the whole car's CoG
  axis_sum: {type: '0'}
  axis:     {type: '1'}                  # v: the roll axis
  yaw:      {type: '1'}                  # r
  roll:     {type: '1'}                  # phi'
  mass_u:   {type: I, inertia: m_eq}
  lateral_mass: {type: I, inertia: m}
  yaw_inertia:  {type: I, inertia: J_z}
  roll_inertia: {type: I, inertia: J_roll}
  turning:  {type: MGY, ratio: -m*yaw.f}
  drag:     {type: R, effort: "0.5*rho_a*C_d*A_f*f*abs(f)"}
  rolling_resistance: {type: R, effort: "C_rr*(load_rl + load_rr)*tanh(f/v_rr)"}   # the rear tyres'
  roll_lever: {type: TF, ratio: m_s*h_s/m}
  sink:     {type: MTF, ratio: -h_s*roll_angle}
  base_sum: {type: '0'}                  # u = U + (m_s h_p / m) theta'
  base:     {type: '1'}                  # u: where the tyres push
  pitch:    {type: '1'}                  # theta'
  heave:    {type: '1'}                  # z'
  pitch_inertia: {type: I, inertia: J_pitch}
  heave_mass: {type: I, inertia: m_s}
  pitch_lever: {type: TF, ratio: m_s*h_p/m}
  pitch_sink: {type: MTF, ratio: -h_p*pitch_angle}
  height_sum: {type: '0'}
  height:   {type: '1'}
  weight:   {type: Se, effort: -m_s*g}
  # corners: roll -> wheel travel -> spring travel (motion ratio) -> spring, damper
  lever_fl: {type: TF, ratio: -t_f/2}
  heave_fl: {type: TF, ratio: -1}
  pitch_fl: {type: TF, ratio: -a}
  corner_fl: {type: '0'}
  travel_fl_j: {type: '1'}
  mr_fl:    {type: TF, ratio: MR_f}
  strut_fl: {type: '1'}
  spring_fl: {type: C, stiffness: k_f}
  damper_fl: {type: R, resistance: c_f}
  lever_fr: {type: TF, ratio: t_f/2}
  heave_fr: {type: TF, ratio: -1}
  pitch_fr: {type: TF, ratio: -a}
  corner_fr: {type: '0'}
  travel_fr_j: {type: '1'}
  mr_fr:    {type: TF, ratio: MR_f}
  strut_fr: {type: '1'}
  spring_fr: {type: C, stiffness: k_f}
  damper_fr: {type: R, resistance: c_f}
  lever_rl: {type: TF, ratio: -t_r/2}
  heave_rl: {type: TF, ratio: -1}
  pitch_rl: {type: TF, ratio: b}
  corner_rl: {type: '0'}
  travel_rl_j: {type: '1'}
  mr_rl:    {type: TF, ratio: MR_r}
  strut_rl: {type: '1'}
  spring_rl: {type: C, stiffness: k_r}
  damper_rl: {type: R, resistance: c_r}
  lever_rr: {type: TF, ratio: t_r/2}
  heave_rr: {type: TF, ratio: -1}
  pitch_rr: {type: TF, ratio: b}
  corner_rr: {type: '0'}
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
  steer:    {type: '1'}
  steer_inertia: {type: I, inertia: J_kp}
  steer_damping: {type: R, resistance: c_kp}
  trail_fl: {type: TF, ratio: -t_m}
  trail_fr: {type: TF, ratio: -t_m}
  # front tyres (tyre_combined): along the wheel (road port) and across it (side port)
  long_u_fl: {type: MTF, ratio: cos(delta_fl)}
  long_v_fl: {type: MTF, ratio: sin(delta_fl)}
  long_r_fl: {type: MTF, ratio: a*sin(delta_fl) - (t_f/2)*cos(delta_fl)}
  along_fl:  {type: '0'}                 # u_w, the wheel centre's speed along the wheel; F_x
  steer_u_fl: {type: MTF, ratio: -sin(delta_fl)}
  steer_v_fl: {type: MTF, ratio: cos(delta_fl)}
  steer_r_fl: {type: MTF, ratio: a*cos(delta_fl) + (t_f/2)*sin(delta_fl)}
  contact_fl: {type: '0'}                # the contact patch's lateral velocity; F_y
  scrub_mtf_fl: {type: MTF, ratio: cos(delta_fl)*scrub_fl}   # travel -> the patch's outward scrub
  hold_fl:   {type: Sf, flow: 0}         # no wheel hop: the hub held
  long_u_fr: {type: MTF, ratio: cos(delta_fr)}
  long_v_fr: {type: MTF, ratio: sin(delta_fr)}
  long_r_fr: {type: MTF, ratio: a*sin(delta_fr) + (t_f/2)*cos(delta_fr)}
  along_fr:  {type: '0'}
  steer_u_fr: {type: MTF, ratio: -sin(delta_fr)}
  steer_v_fr: {type: MTF, ratio: cos(delta_fr)}
  steer_r_fr: {type: MTF, ratio: a*cos(delta_fr) - (t_f/2)*sin(delta_fr)}
  contact_fr: {type: '0'}
  scrub_mtf_fr: {type: MTF, ratio: -cos(delta_fr)*scrub_fr}
  hold_fr:   {type: Sf, flow: 0}
  # rear tyres (the handling car's, lateral only: free-rolling), each in its own axes (its toe)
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
bonds:
  # powertrain (sedan_manual.yaml's)
  - [engine.shaft, converter.input]
  - [converter.output, gearbox.input]
  - [gearbox.output, final_drive.input]
  - [final_drive.left, wheel_fl.axle]
  - [final_drive.right, wheel_fr.axle]
  - [wheel_fl.contact, tyre_fl.rim]
  - [wheel_fr.contact, tyre_fr.rim]
  # chassis (handling_car.yaml's)
  - [forward, mass_u]
  - [lateral, lateral_mass]
  - [yaw, yaw_inertia]
  - [roll, roll_inertia]
  - [forward, turning]
  - [turning, lateral]
  - [forward, drag]
  - [base, rolling_resistance]
  - [forward, base_sum]
  - [pitch, pitch_lever]
  - [pitch_lever, base_sum]
  - [base_sum, base]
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
  # front left tyre
  - [base, long_u_fl]
  - [long_u_fl, along_fl]
  - [axis, long_v_fl]
  - [long_v_fl, along_fl]
  - [yaw, long_r_fl]
  - [long_r_fl, along_fl]
  - [along_fl, tyre_fl.road]
  - [base, steer_u_fl]
  - [steer_u_fl, contact_fl]
  - [axis, steer_v_fl]
  - [steer_v_fl, contact_fl]
  - [yaw, steer_r_fl]
  - [steer_r_fl, contact_fl]
  - [travel_fl_j, scrub_mtf_fl]
  - [scrub_mtf_fl, contact_fl]
  - [steer, trail_fl]
  - [trail_fl, contact_fl]
  - [contact_fl, tyre_fl.side]
  - [tyre_fl.hub, hold_fl]
  # front right tyre
  - [base, long_u_fr]
  - [long_u_fr, along_fr]
  - [axis, long_v_fr]
  - [long_v_fr, along_fr]
  - [yaw, long_r_fr]
  - [long_r_fr, along_fr]
  - [along_fr, tyre_fr.road]
  - [base, steer_u_fr]
  - [steer_u_fr, contact_fr]
  - [axis, steer_v_fr]
  - [steer_v_fr, contact_fr]
  - [yaw, steer_r_fr]
  - [steer_r_fr, contact_fr]
  - [travel_fr_j, scrub_mtf_fr]
  - [scrub_mtf_fr, contact_fr]
  - [steer, trail_fr]
  - [trail_fr, contact_fr]
  - [contact_fr, tyre_fr.side]
  - [tyre_fr.hub, hold_fr]
  # rear tyres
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
simulation: {t_end: 40, method: rk4, dt: 0.00125, output_dt: 0.01}
