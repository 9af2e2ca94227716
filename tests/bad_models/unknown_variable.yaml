# expect: line 12: element 'damper', effort: 'body.q' is not a variable of a I (available: body.e, body.f, body.p)
name: quarter
parameters:
  m: 250         # body mass [kg]
  k: 16000       # stiffness [N/m]
  c: 1000        # damping [N s/m]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  wheel:  {type: '1'}
  body:   {type: I, inertia: m}
  spring: {type: C, stiffness: k}
  damper: {type: R, effort: "c*f + 10*body.q"}
bonds:
  - [road, wheel]
  - [wheel, body]
  - [wheel, spring]
  - [wheel, damper]
