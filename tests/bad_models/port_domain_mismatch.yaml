# expect: line 17: port 'top': joins port 'top' (rotational) to port 'strut.top' (translational): a bond joins ports of the same domain
name: quarter
parameters:
  m: 250         # body mass [kg]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  body_v: {type: '1'}
  body:   {type: I, inertia: m}
  road_2: {type: Sf, flow: 0}
submodels:
  strut:  {file: ../../examples/strut.yaml, parameters: {k: 16000}}
bonds:
  - [road, strut.bottom]
  - [road_2, body_v]
  - [body_v, body]
ports:
  top: {element: strut.top, domain: rotational}
