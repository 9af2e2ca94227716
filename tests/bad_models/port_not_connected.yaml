# expect: line 10: port 'strut.bottom' (translational): is not connected: a port of submodel instance 'strut' takes exactly one bond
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
  - [road, body_v]
  - [strut.top, body_v]
  - [body_v, body]
