# expect: line 12: bond 1 [road, strut.bttom]: 'bttom' is not a port of submodel instance 'strut' (its ports: bottom, top)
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
  - [road, strut.bttom]
  - [strut.top, body_v]
  - [body_v, body]
