# Half car with fixed suspension: heave and pitch over a sinusoidal bump (seed 001, Table 3.2).
name: half_car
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
