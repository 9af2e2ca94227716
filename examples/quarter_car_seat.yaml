# A quarter car with a driver's seat: a 2 kg seat mass on a soft cushion rides on the 250 kg body.
# The seat hardly loads the body, so the coupling is one way: `powerbond partition` finds it, cuts
# the bond, and the quarter car drives the seat through the body's velocity (docs/reduction.md).
name: quarter_car_seat
parameters:
  m_body: 250    # a quarter of the body [kg]
  m_wheel: 40    # wheel and hub [kg]
  k_s: 16000     # suspension stiffness [N/m]
  c_s: 1000      # suspension damping [N s/m]
  k_t: 200000    # tyre radial stiffness [N/m]
  m_seat: 2      # seat and a share of the driver's mass [kg]
  k_seat: 2000   # cushion stiffness [N/m]
  c_seat: 40     # cushion damping [N s/m]
  h: 0.05        # road amplitude [m]
  freq: 1.5      # road frequency [Hz]
elements:
  road:     {type: Sf, flow: "2*pi*freq*h*cos(2*pi*freq*t)"}
  tyre_f:   {type: '0'}
  tyre:     {type: C, stiffness: k_t}
  wheel_v:  {type: '1'}
  wheel:    {type: I, inertia: m_wheel}
  susp_f:   {type: '0'}
  susp_v:   {type: '1'}
  spring:   {type: C, stiffness: k_s}
  damper:   {type: R, resistance: c_s}
  body_v:   {type: '1'}
  body:     {type: I, inertia: m_body}
  seat_f:   {type: '0'}
  seat_rel: {type: '1'}
  cushion:  {type: C, stiffness: k_seat}
  cushion_c: {type: R, resistance: c_seat}
  seat_v:   {type: '1'}
  seat:     {type: I, inertia: m_seat}
bonds:
  - [road, tyre_f]
  - [tyre_f, tyre]
  - [tyre_f, wheel_v]
  - [wheel_v, wheel]
  - [wheel_v, susp_f]
  - [susp_f, susp_v]
  - [susp_v, spring]
  - [susp_v, damper]
  - [susp_f, body_v]
  - [body_v, body]
  - [body_v, seat_f]
  - [seat_f, seat_rel]
  - [seat_rel, cushion]
  - [seat_rel, cushion_c]
  - [seat_f, seat_v]
  - [seat_v, seat]
simulation: {t_end: 5, method: rk4, dt: 0.0005, output_dt: 0.005}
