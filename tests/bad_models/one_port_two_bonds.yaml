# expect: line 10: element 'body' (I): a one-port element needs exactly one bond, it has 2
name: quarter
parameters:
  m: 250         # body mass [kg]
  k: 16000       # stiffness [N/m]
  c: 1000        # damping [N s/m]
elements:
  road:   {type: '0'}
  wheel:  {type: '1'}
  body:   {type: I, inertia: m}
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
bonds:
  - [road, wheel]
  - [wheel, body]
  - [wheel, spring]
  - [wheel, damper]
  - [road, body]
