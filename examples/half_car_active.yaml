# The half car of half_car.yaml with a force actuator in each strut (seed 001 §2.17, active suspension).
# Each actuator's force is a state feedback u = -g . x; with all gains 0 (the default) the car is
# passive. examples/active_suspension.py designs the gains by LQR and compares over the bump.
name: half_car_active
parameters:
  m: 1080        # body mass [kg]
  J: 250         # pitch inertia about the centre of gravity [kg m^2]
  a: 1.1         # centre of gravity to rear axle [m]
  b: 0.9         # centre of gravity to front axle [m]
  k_f: 20000     # front suspension stiffness [N/m]
  c_f: 100       # front damping [N s/m]
  k_r: 20000     # rear suspension stiffness [N/m]
  c_r: 100       # rear damping [N s/m]
  h: 0.1         # bump height [m]
  l: 0.3         # bump length [m]
  v: 1.0         # forward speed [m/s]
  t_r: (a + b) / v          # the rear wheel meets the bump this much later [s]
  g_f1: 0        # front actuator gains on spring_f.q [N/m], spring_r.q [N/m], body.p [1/s], body_J.p [m/s]
  g_f2: 0
  g_f3: 0
  g_f4: 0
  g_r1: 0        # rear actuator gains, the same states
  g_r2: 0
  g_r3: 0
  g_r4: 0
signals:
  u_f: -(g_f1*spring_f.q + g_f2*spring_r.q + g_f3*body.p + g_f4*body_J.p)   # front actuator force [N]
  u_r: -(g_r1*spring_f.q + g_r2*spring_r.q + g_r3*body.p + g_r4*body_J.p)   # rear actuator force [N]
elements:
  road_f:   {type: Sf, flow: "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"}
  road_r:   {type: Sf, flow: "h*pi*v/l*cos(pi*v*(t - t_r)/l) if t_r <= t <= t_r + l/v else 0"}
  front:    {type: '0'}
  rear:     {type: '0'}
  strut_f:  {type: '1'}
  strut_r:  {type: '1'}
  spring_f: {type: C, stiffness: k_f}
  damper_f: {type: R, resistance: c_f}
  spring_r: {type: C, stiffness: k_r}
  damper_r: {type: R, resistance: c_r}
  act_f:    {type: MSe, effort: u_f}   # pushes the strut apart: strut force = spring + damper - u
  act_r:    {type: MSe, effort: u_r}
  lever_f:  {type: TF, ratio: 1/b}     # e_in = n e_out, f_out = n f_in: pitch rate = (1/b) x point velocity
  lever_r:  {type: TF, ratio: -1/a}
  heave:    {type: '1'}
  pitch:    {type: '1'}
  body:     {type: I, inertia: m}
  body_J:   {type: I, inertia: J}
bonds:            # [tail, head]: positive power flows from tail to head
  - [road_f, front]
  - [front, strut_f]
  - [strut_f, spring_f]
  - [strut_f, damper_f]
  - [front, heave]
  - [front, lever_f]
  - [lever_f, pitch]
  - [road_r, rear]
  - [rear, strut_r]
  - [strut_r, spring_r]
  - [strut_r, damper_r]
  - [rear, heave]
  - [rear, lever_r]
  - [lever_r, pitch]
  - [heave, body]
  - [pitch, body_J]
  - [act_f, strut_f]
  - [act_r, strut_r]
