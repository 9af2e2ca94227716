# A car that turns: a planar chassis on four tyres (issue 19's first chassis; seed 002's car turns
# and rolls, this one turns): the body's longitudinal and lateral velocities u, v and yaw rate r in
# its own axes, with the Euler coupling of a turning frame,
#   m (u' - r v) = F_x,   m (v' + r u) = F_y,   J_z r' = M_z      (an MGY of modulus -m r between u and v)
# Each tyre at (x, y) from the centre of gravity (x forward, y to the left), steered by delta
# (front: the steering input, rear: 0), slips sideways at
#   v_c = -sin(delta) u + cos(delta) v + (x cos(delta) + y sin(delta)) r     (MTFs from u, v, r)
# and its lateral force F_c (Pacejka's magic formula in the relaxed slip alpha' = q / sigma, the
# tread's lateral deflection q a C, sliding |v_l| q / sigma an R in parallel, as tyre_magic.yaml
# longitudinally) goes back through the same MTFs as the body's forces and yaw moment. The wheels
# roll free (no longitudinal tyre force); a PI force at the centre of gravity holds the speed at
# u_ref. Normal loads: static, plus the lateral transfer m a_y h / w shared by the axles as the
# weight (a_y = u r, quasi-static: no roll degree of freedom). Typical mid-size values; the tyre's
# coefficients a dry-road set (B 9 front and 11 rear, C 1.3, D 1, E 0: cornering stiffness
# B C D F_z; with the same B front and rear such a car steers neutrally, whatever its weight split).
# Inputs as expressions: steering delta(t) [rad]; a step of steer_step at t_step.
name: planar_car
parameters:
  m: 1500        # mass [kg]
  J_z: 2500      # yaw inertia [kg m^2]
  a: 1.2         # centre of gravity to front axle [m]
  b: 1.5         # centre of gravity to rear axle [m]
  w: 1.55        # track [m]
  h: 0.55        # centre of gravity height [m]
  g: 9.81
  B_f: 9.0       # magic formula, lateral: stiffness factor, front tyres [1/rad]
  B_r: 11.0      # rear (stiffer: the car understeers)
  C: 1.3         # shape factor
  D: 1.0         # peak friction coefficient
  E: 0.0         # curvature factor
  sigma: 0.5     # lateral relaxation length [m]
  u_ref: 20.0    # speed held [m/s]
  k_u: 5.0       # speed controller, proportional [1/s]
  k_ui: 2.0      # integral [1/s^2]
  steer_step: 0.01   # steering step [rad] (at the front wheels)
  t_step: 0.5    # [s]
  L: a + b
signals:
  delta: "steer_step if t >= t_step else 0"            # front wheels' steering angle [rad]
  yaw_rate: yaw.f                                      # r [rad/s]
  speed: forward.f                                     # u [m/s]
  lateral_speed: sideways.f                            # v [m/s]
  lateral_acceleration: speed*yaw_rate                 # quasi-static a_y = u r [m/s^2]
  speed_error: {der: u_ref - speed}
  heading: {der: yaw_rate}                             # psi [rad]
  x_position: {der: speed*cos(heading) - lateral_speed*sin(heading)}   # [m]
  y_position: {der: speed*sin(heading) + lateral_speed*cos(heading)}   # [m]
  load_fl: max(m*g*b/L/2 - m*lateral_acceleration*h/w*b/L, 0)      # F_z [N]
  rolling_speed_fl: abs(cos(delta)*(speed - (w/2)*yaw_rate) + sin(delta)*(lateral_speed + (a)*yaw_rate))
  slip_angle_fl: deflection_fl.q/sigma                # alpha' [rad]
  load_fr: max(m*g*b/L/2 + m*lateral_acceleration*h/w*b/L, 0)      # F_z [N]
  rolling_speed_fr: abs(cos(delta)*(speed - (-w/2)*yaw_rate) + sin(delta)*(lateral_speed + (a)*yaw_rate))
  slip_angle_fr: deflection_fr.q/sigma                # alpha' [rad]
  load_rl: max(m*g*a/L/2 - m*lateral_acceleration*h/w*a/L, 0)      # F_z [N]
  rolling_speed_rl: abs(cos(0)*(speed - (w/2)*yaw_rate) + sin(0)*(lateral_speed + (-b)*yaw_rate))
  slip_angle_rl: deflection_rl.q/sigma                # alpha' [rad]
  load_rr: max(m*g*a/L/2 + m*lateral_acceleration*h/w*a/L, 0)      # F_z [N]
  rolling_speed_rr: abs(cos(0)*(speed - (-w/2)*yaw_rate) + sin(0)*(lateral_speed + (-b)*yaw_rate))
  slip_angle_rr: deflection_rr.q/sigma                # alpha' [rad]
elements:
  forward:  {type: '1'}                  # u
  sideways: {type: '1'}                  # v
  yaw:      {type: '1'}                  # r
  mass_u:   {type: I, inertia: m, p0: m*u_ref}
  mass_v:   {type: I, inertia: m}
  inertia_r: {type: I, inertia: J_z}
  turning:  {type: MGY, ratio: -m*yaw.f}  # the Euler coupling of the turning axes
  drive:    {type: MSe, effort: m*(k_u*(u_ref - speed) + k_ui*speed_error)}    # [N]
  steer_u_fl: {type: MTF, ratio: -sin(delta)}
  steer_v_fl: {type: MTF, ratio: cos(delta)}
  steer_r_fl: {type: MTF, ratio: (a)*cos(delta) + (w/2)*sin(delta)}
  contact_fl: {type: '0'}             # the tyre's lateral force, its lateral slip velocity
  deflection_fl: {type: C, effort: "load_fl*D*sin(C*atan(B_f*q/sigma - E*(B_f*q/sigma - atan(B_f*q/sigma))))"}
  sliding_fl: {type: R, flow: "rolling_speed_fl*deflection_fl.q/sigma"}
  steer_u_fr: {type: MTF, ratio: -sin(delta)}
  steer_v_fr: {type: MTF, ratio: cos(delta)}
  steer_r_fr: {type: MTF, ratio: (a)*cos(delta) + (-w/2)*sin(delta)}
  contact_fr: {type: '0'}             # the tyre's lateral force, its lateral slip velocity
  deflection_fr: {type: C, effort: "load_fr*D*sin(C*atan(B_f*q/sigma - E*(B_f*q/sigma - atan(B_f*q/sigma))))"}
  sliding_fr: {type: R, flow: "rolling_speed_fr*deflection_fr.q/sigma"}
  steer_v_rl: {type: TF, ratio: 1}
  steer_r_rl: {type: TF, ratio: -b}
  contact_rl: {type: '0'}             # the tyre's lateral force, its lateral slip velocity
  deflection_rl: {type: C, effort: "load_rl*D*sin(C*atan(B_r*q/sigma - E*(B_r*q/sigma - atan(B_r*q/sigma))))"}
  sliding_rl: {type: R, flow: "rolling_speed_rl*deflection_rl.q/sigma"}
  steer_v_rr: {type: TF, ratio: 1}
  steer_r_rr: {type: TF, ratio: -b}
  contact_rr: {type: '0'}             # the tyre's lateral force, its lateral slip velocity
  deflection_rr: {type: C, effort: "load_rr*D*sin(C*atan(B_r*q/sigma - E*(B_r*q/sigma - atan(B_r*q/sigma))))"}
  sliding_rr: {type: R, flow: "rolling_speed_rr*deflection_rr.q/sigma"}
bonds:
  - [forward, mass_u]
  - [sideways, mass_v]
  - [yaw, inertia_r]
  - [forward, turning]
  - [turning, sideways]
  - [drive, forward]
  - [forward, steer_u_fl]
  - [steer_u_fl, contact_fl]
  - [sideways, steer_v_fl]
  - [steer_v_fl, contact_fl]
  - [yaw, steer_r_fl]
  - [steer_r_fl, contact_fl]
  - [contact_fl, deflection_fl]
  - [contact_fl, sliding_fl]
  - [forward, steer_u_fr]
  - [steer_u_fr, contact_fr]
  - [sideways, steer_v_fr]
  - [steer_v_fr, contact_fr]
  - [yaw, steer_r_fr]
  - [steer_r_fr, contact_fr]
  - [contact_fr, deflection_fr]
  - [contact_fr, sliding_fr]
  - [sideways, steer_v_rl]
  - [steer_v_rl, contact_rl]
  - [yaw, steer_r_rl]
  - [steer_r_rl, contact_rl]
  - [contact_rl, deflection_rl]
  - [contact_rl, sliding_rl]
  - [sideways, steer_v_rr]
  - [steer_v_rr, contact_rr]
  - [yaw, steer_r_rr]
  - [steer_r_rr, contact_rr]
  - [contact_rr, deflection_rr]
  - [contact_rr, sliding_rr]
simulation: {t_end: 6, method: rk4, dt: 0.001, output_dt: 0.01}
