# expect: line 16: port 'mount': a port is {element: JUNCTION, domain: DOMAIN}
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
  - [body_v, body]
ports:
  mount: body_v
