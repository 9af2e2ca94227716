# expect: bad_strut.yaml: line 10: element 'spring': unknown law 'stifness' for C
name: quarter
parameters:
  m: 250         # body mass [kg]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  body_v: {type: '1'}
  body:   {type: I, inertia: m}
submodels:
  strut:  {file: bad_strut.yaml, parameters: {k: 16000}}
bonds:
  - [road, strut.bottom]
  - [strut.top, body_v]
  - [body_v, body]
# expect: line 10: submodel 'strut'
