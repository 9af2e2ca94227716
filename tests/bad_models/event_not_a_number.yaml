# expect: event 'shift': the condition body.f > 1 and t > 2 is not a number that crosses zero
name: quarter
parameters:
  m: 250         # body mass [kg]
  k: 16000       # stiffness [N/m]
elements:
  road:   {type: Sf, flow: "0.05*sin(2*pi*t)"}
  wheel:  {type: '1'}
  body:   {type: I, inertia: m}
  spring: {type: C, stiffness: k}
bonds:
  - [road, wheel]
  - [wheel, body]
  - [wheel, spring]
discrete:
  gear: 1
events:
  shift: {when: body.f > 1 and t > 2, do: {gear: 2}}
