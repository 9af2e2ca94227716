# expect: line 10: submodel 'strut': the file 'no_such_strut.yaml' does not exist
name: quarter
parameters:
  m: 250         # body mass [kg]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  body_v: {type: '1'}
  body:   {type: I, inertia: m}
submodels:
  strut:  {file: no_such_strut.yaml, parameters: {k: 16000}}
bonds:
  - [road, strut.bottom]
  - [strut.top, body_v]
  - [body_v, body]
