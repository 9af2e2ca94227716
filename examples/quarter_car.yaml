# A quarter car: one strut.yaml instance between the body and the wheel, a tyre spring under the wheel,
# driven by the road's vertical velocity (docs/submodels.md).
name: quarter_car
parameters:
  m_body: 250    # a quarter of the body [kg]
  m_wheel: 40    # wheel, hub and half the arm [kg]
  k_s: 16000     # suspension stiffness [N/m]
  c_s: 1000      # suspension damping [N s/m]
  k_t: 200000    # tyre radial stiffness [N/m]
  c_t: 200       # tyre damping [N s/m]
  h: 0.05        # road amplitude [m]
  freq: 1.5      # road frequency [Hz]
submodels:
  suspension: {file: strut.yaml, parameters: {k: k_s, c: c_s}}
elements:
  road:       {type: Sf, flow: "2*pi*freq*h*cos(2*pi*freq*t)"}   # road height h sin(2 pi freq t)
  contact:    {type: '0'}   # the tyre force
  tyre:       {type: '1'}   # tyre compression rate: road minus wheel velocity
  tyre_k:     {type: C, stiffness: k_t}
  tyre_c:     {type: R, resistance: c_t}
  wheel_v:    {type: '1'}   # the wheel's velocity
  wheel:      {type: I, inertia: m_wheel}
  body_v:     {type: '1'}   # the body's velocity
  body:       {type: I, inertia: m_body}
bonds:
  - [road, contact]
  - [contact, tyre]
  - [tyre, tyre_k]
  - [tyre, tyre_c]
  - [contact, wheel_v]
  - [wheel_v, wheel]
  - [wheel_v, suspension.bottom]
  - [suspension.top, body_v]
  - [body_v, body]
simulation: {t_end: 5, method: rk4, dt: 0.0005}
