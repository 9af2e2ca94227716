# expect: input 'v_ref'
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
inputs:
  v_ref: {file: data/time_backwards.csv, column: speed}
# expect: data/time_backwards.csv, line 4: time (column 't') must increase strictly: 2 then 1
