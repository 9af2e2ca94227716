# expect: line 19: discrete variable 'gear': unknown key 'duty' (allowed: initial, mean)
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
discrete:
  gear: {initial: 1, duty: 0.5}
