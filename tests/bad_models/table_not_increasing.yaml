# expect: line 16: table 'gain': the axis must increase strictly: 2 then 1 at positions 2 and 3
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
tables:
  gain: {x: [0, 2, 1], values: [0, 1, 2]}
