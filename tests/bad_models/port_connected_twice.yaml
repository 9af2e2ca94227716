# expect: line 14: port 'strut.top' (translational): is connected 2 times (bond 2 [strut.top, body_v], bond 3 [strut.top, body_v]): a port takes exactly one bond
name: quarter
parameters:
  m: 250         # body mass [kg]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  body_v: {type: '1'}
  body:   {type: I, inertia: m}
submodels:
  strut:  {file: ../../examples/strut.yaml, parameters: {k: 16000}}
bonds:
  - [road, strut.bottom]
  - [strut.top, body_v]
  - [strut.top, body_v]
  - [body_v, body]
