# Full car, 7 degrees of freedom (seed 001's full-car ride model; issue 19): the body's heave z,
# pitch theta (nose up positive) and roll phi (left side up positive) on four corners, each a
# suspension (spring k_s, damper c_s) to its wheel (unsprung mass m_w) and a tyre (spring k_t,
# damper c_t) to the road; typical mid-size sedan values (seed 001 gives a half car's only). A corner at (x, y) from the centre of gravity (x forward,
# y to the left) moves the body's point there with
#   v_c = z' + x theta' + y phi'
# and takes the suspension's force F back as a heave force F, a pitch torque x F and a roll torque
# y F (TFs of ratio 1/x and 1/y, as half_car.yaml's levers). The road moves each tyre's foot with
# the velocity of its input (road_fl ... road_rr, Sf): here a 5 cm, 0.4 m bump under the left
# wheels at 5 m/s, the rear l/v later: it heaves, pitches and rolls the body.
name: full_car
parameters:
  m: 1400        # body (sprung) mass [kg]
  J_y: 2100      # pitch inertia [kg m^2]
  J_x: 550       # roll inertia [kg m^2]
  a: 1.2         # centre of gravity to front axle [m]
  b: 1.5         # centre of gravity to rear axle [m]
  w_f: 1.55      # front track [m]
  w_r: 1.53      # rear track [m]
  k_sf: 23000    # front suspension stiffness, at the wheel [N/m]
  k_sr: 21000    # rear [N/m]
  c_sf: 1800     # front damping [N s/m]
  c_sr: 1600     # rear [N s/m]
  m_wf: 40       # front unsprung mass, each [kg]
  m_wr: 35       # rear [kg]
  k_t: 200000    # tyre vertical stiffness [N/m]
  c_t: 0         # tyre damping [N s/m]
  h: 0.05        # bump height [m]
  l: 0.4         # bump length [m]
  v: 5.0         # forward speed [m/s]
  t_r: (a + b)/v # the rear wheels meet the bump this much later [s]
elements:
  heave:  {type: '1'}
  pitch:  {type: '1'}
  roll:   {type: '1'}
  body:   {type: I, inertia: m}
  body_pitch: {type: I, inertia: J_y}
  body_roll:  {type: I, inertia: J_x}
  road_fl:    {type: Sf, flow: "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"}
  foot_fl:    {type: '0'}                     # the tyre's force
  tyre_fl:    {type: '1'}                     # road minus wheel velocity
  tyre_spring_fl: {type: C, stiffness: k_t}
  tyre_damper_fl: {type: R, resistance: c_t}
  wheel_fl:   {type: '1'}
  wheel_mass_fl: {type: I, inertia: m_wf}
  corner_fl:  {type: '0'}                     # the suspension's force
  strut_fl:   {type: '1'}                     # wheel minus body-point velocity
  spring_fl:  {type: C, stiffness: k_sf}
  damper_fl:  {type: R, resistance: c_sf}
  pitch_lever_fl: {type: TF, ratio: 1/(a)}
  roll_lever_fl:  {type: TF, ratio: 1/(w_f/2)}
  road_fr:    {type: Sf, flow: 0}
  foot_fr:    {type: '0'}                     # the tyre's force
  tyre_fr:    {type: '1'}                     # road minus wheel velocity
  tyre_spring_fr: {type: C, stiffness: k_t}
  tyre_damper_fr: {type: R, resistance: c_t}
  wheel_fr:   {type: '1'}
  wheel_mass_fr: {type: I, inertia: m_wf}
  corner_fr:  {type: '0'}                     # the suspension's force
  strut_fr:   {type: '1'}                     # wheel minus body-point velocity
  spring_fr:  {type: C, stiffness: k_sf}
  damper_fr:  {type: R, resistance: c_sf}
  pitch_lever_fr: {type: TF, ratio: 1/(a)}
  roll_lever_fr:  {type: TF, ratio: 1/(-w_f/2)}
  road_rl:    {type: Sf, flow: "h*pi*v/l*cos(pi*v*(t - t_r)/l) if t_r <= t <= t_r + l/v else 0"}
  foot_rl:    {type: '0'}                     # the tyre's force
  tyre_rl:    {type: '1'}                     # road minus wheel velocity
  tyre_spring_rl: {type: C, stiffness: k_t}
  tyre_damper_rl: {type: R, resistance: c_t}
  wheel_rl:   {type: '1'}
  wheel_mass_rl: {type: I, inertia: m_wr}
  corner_rl:  {type: '0'}                     # the suspension's force
  strut_rl:   {type: '1'}                     # wheel minus body-point velocity
  spring_rl:  {type: C, stiffness: k_sr}
  damper_rl:  {type: R, resistance: c_sr}
  pitch_lever_rl: {type: TF, ratio: 1/(-b)}
  roll_lever_rl:  {type: TF, ratio: 1/(w_r/2)}
  road_rr:    {type: Sf, flow: 0}
  foot_rr:    {type: '0'}                     # the tyre's force
  tyre_rr:    {type: '1'}                     # road minus wheel velocity
  tyre_spring_rr: {type: C, stiffness: k_t}
  tyre_damper_rr: {type: R, resistance: c_t}
  wheel_rr:   {type: '1'}
  wheel_mass_rr: {type: I, inertia: m_wr}
  corner_rr:  {type: '0'}                     # the suspension's force
  strut_rr:   {type: '1'}                     # wheel minus body-point velocity
  spring_rr:  {type: C, stiffness: k_sr}
  damper_rr:  {type: R, resistance: c_sr}
  pitch_lever_rr: {type: TF, ratio: 1/(-b)}
  roll_lever_rr:  {type: TF, ratio: 1/(-w_r/2)}
bonds:            # [tail, head]: positive power flows from tail to head
  - [heave, body]
  - [pitch, body_pitch]
  - [roll, body_roll]
  - [road_fl, foot_fl]
  - [foot_fl, tyre_fl]
  - [tyre_fl, tyre_spring_fl]
  - [tyre_fl, tyre_damper_fl]
  - [foot_fl, wheel_fl]
  - [wheel_fl, wheel_mass_fl]
  - [wheel_fl, corner_fl]
  - [corner_fl, strut_fl]
  - [strut_fl, spring_fl]
  - [strut_fl, damper_fl]
  - [corner_fl, heave]
  - [corner_fl, pitch_lever_fl]
  - [pitch_lever_fl, pitch]
  - [corner_fl, roll_lever_fl]
  - [roll_lever_fl, roll]
  - [road_fr, foot_fr]
  - [foot_fr, tyre_fr]
  - [tyre_fr, tyre_spring_fr]
  - [tyre_fr, tyre_damper_fr]
  - [foot_fr, wheel_fr]
  - [wheel_fr, wheel_mass_fr]
  - [wheel_fr, corner_fr]
  - [corner_fr, strut_fr]
  - [strut_fr, spring_fr]
  - [strut_fr, damper_fr]
  - [corner_fr, heave]
  - [corner_fr, pitch_lever_fr]
  - [pitch_lever_fr, pitch]
  - [corner_fr, roll_lever_fr]
  - [roll_lever_fr, roll]
  - [road_rl, foot_rl]
  - [foot_rl, tyre_rl]
  - [tyre_rl, tyre_spring_rl]
  - [tyre_rl, tyre_damper_rl]
  - [foot_rl, wheel_rl]
  - [wheel_rl, wheel_mass_rl]
  - [wheel_rl, corner_rl]
  - [corner_rl, strut_rl]
  - [strut_rl, spring_rl]
  - [strut_rl, damper_rl]
  - [corner_rl, heave]
  - [corner_rl, pitch_lever_rl]
  - [pitch_lever_rl, pitch]
  - [corner_rl, roll_lever_rl]
  - [roll_lever_rl, roll]
  - [road_rr, foot_rr]
  - [foot_rr, tyre_rr]
  - [tyre_rr, tyre_spring_rr]
  - [tyre_rr, tyre_damper_rr]
  - [foot_rr, wheel_rr]
  - [wheel_rr, wheel_mass_rr]
  - [wheel_rr, corner_rr]
  - [corner_rr, strut_rr]
  - [strut_rr, spring_rr]
  - [strut_rr, damper_rr]
  - [corner_rr, heave]
  - [corner_rr, pitch_lever_rr]
  - [pitch_lever_rr, pitch]
  - [corner_rr, roll_lever_rr]
  - [roll_lever_rr, roll]
simulation: {t_end: 3, method: rk4, dt: 0.0005, output_dt: 0.005}
