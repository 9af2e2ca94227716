# expect: line 5: parameter 'k': bad expression: dunder names are not allowed
name: quarter
parameters:
  m: 250         # body mass [kg]
  k: m.__class__
  c: 1000        # damping [N s/m]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  wheel:  {type: '1'}
  body:   {type: I, inertia: m}
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
bonds:
  - [road, wheel]
  - [wheel, body]
  - [wheel, spring]
  - [wheel, damper]
