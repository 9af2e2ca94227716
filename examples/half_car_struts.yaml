# examples/half_car.yaml with each axle's spring and damper an instance of strut.yaml (docs/submodels.md):
# the same state equations, the states named front.spring.q and rear.spring.q.
name: half_car_struts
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
submodels:                  # file relative to this file; parameters: expressions of this file's names
  front: {file: strut.yaml, parameters: {k: k_f, c: c_f}}
  rear:  {file: strut.yaml, parameters: {k: k_r, c: c_r}}
elements:
  road_f:   {type: Sf, flow: "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"}
  road_r:   {type: Sf, flow: "h*pi*v/l*cos(pi*v*(t - t_r)/l) if t_r <= t <= t_r + l/v else 0"}
  mount_f:  {type: '0'}     # where the front strut meets the body: its force drives heave and pitch
  mount_r:  {type: '0'}
  lever_f:  {type: TF, ratio: 1/b}     # e_in = n e_out, f_out = n f_in: pitch rate = (1/b) x point velocity
  lever_r:  {type: TF, ratio: -1/a}
  heave:    {type: '1'}
  pitch:    {type: '1'}
  body:     {type: I, inertia: m}
  body_J:   {type: I, inertia: J}
bonds:            # [tail, head]: positive power flows from tail to head; front.top is a port of front
  - [road_f, front.bottom]
  - [front.top, mount_f]
  - [mount_f, heave]
  - [mount_f, lever_f]
  - [lever_f, pitch]
  - [road_r, rear.bottom]
  - [rear.top, mount_r]
  - [mount_r, heave]
  - [mount_r, lever_r]
  - [lever_r, pitch]
  - [heave, body]
  - [pitch, body_J]
