# expect: line 20: simulation setting 'solver': unknown setting (known: t_end, dt, output_dt, rtol, atol, method, stiff)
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
simulation:
  t_end: 2
  solver: rk4
