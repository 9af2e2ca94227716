# expect: line 24: table 'torque': values row 2 has 2 numbers for 3 y values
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
  damper: {type: R, resistance: c}
bonds:
  - [road, wheel]
  - [wheel, body]
  - [wheel, spring]
  - [wheel, damper]
tables:
  torque:
    x: [1000, 2000]
    y: [0, 0.5, 1]
    values:
      - [0, 50, 90]
      - [0, 60]
