# A friction clutch engaging two inertias: an engine-side inertia spinning at w10 drives a load at
# rest through a dry clutch of capacity Tc. It slips (forward: the engine side is faster), locks
# when the speeds meet, and slips again when a load torque step asks more than Tc.
# Closed form (docs/events.md): slipping, J1 w1' = T1 - Tc and J2 w2' = Tc - T2, so the lock comes at
# t = w10 / ((Tc - T1)/J1 + (Tc - T2)/J2) = 50/19 s, having dissipated Tc*w10*t/2; locked, the clutch
# holds (J2*T1 + J1*T2)/(J1 + J2); after the step that is 25 N m > Tc and it slips from t_step on.
name: clutch
parameters:
  T1: 10.0       # engine torque [N m]
  T2: 2.0        # load torque before the step [N m]
  T2b: 55.0      # load torque after the step [N m]
  t_step: 6.0    # time of the load step [s]
  J1: 1.0        # engine-side inertia [kg m^2]
  J2: 2.0        # load-side inertia [kg m^2]
  Tc: 20.0       # clutch torque capacity [N m]
  w10: 50.0      # initial engine-side speed [rad/s]
elements:
  engine:  {type: Se, effort: T1}
  input:   {type: '1'}
  J_in:    {type: I, inertia: J1, p0: J1*w10}
  torque:  {type: '0'}             # the torque the clutch transmits
  clutch:  {type: R, friction: Tc} # stick-slip: +-Tc slipping, |e| <= Tc stuck
  output:  {type: '1'}
  J_out:   {type: I, inertia: J2}
  load:    {type: Se, effort: "-T2 if t < t_step else -T2b"}
bonds:
  - [engine, input]
  - [input, J_in]
  - [input, torque]
  - [torque, clutch]
  - [torque, output]
  - [output, J_out]
  - [load, output]
signals:
  slip: J_in.f - J_out.f                              # [rad/s]
  dissipated: {der: clutch.e*clutch.f}                # energy lost in the clutch [J]
  supplied: {der: engine.e*engine.f + load.e*load.f}  # work of the two torques [J]
simulation:
  t_end: 9
  method: rk4
  dt: 0.001
  output_dt: 0.01
