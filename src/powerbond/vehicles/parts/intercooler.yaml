# Charge-air cooler and the boost volume behind it (seed 002: "an air to air intercooler" between the
# compressor and the throttle): the compressor's air cooled toward the cooling air T_cool with the
# effectiveness eps, through the core's thermal lag tau, and held in the volume V_b at that temperature,
#   tau dT_ic/dt = T_2 - eps (T_2 - T_cool) - T_ic [K],   p V_b = m R T_ic   (the C's q is the air mass [kg])
# (the lag also keeps the volume's pressure from depending, through T_2, on the flow it sets).
# Its pressure drop is neglected. A pseudo-bond graph (effort pressure [Pa], flow air mass flow
# [kg/s]), as intake_manifold.yaml. Signal input: inlet_temperature T_2 [K] (the compressor's outlet).
name: intercooler
parameters:
  V_b: 0.004        # the cooler, its pipes and the throttle's inlet [m^3]
  eps: 0.7          # effectiveness (typical of an air-to-air cooler at road speed)
  T_cool: 298.15    # cooling air [K]
  tau: 2.0          # the core's thermal time constant [s] (typical of an air-to-air cooler)
  R_air: 287.05     # [J/(kg K)]
  p_start: 101325   # pressure at t = 0 [Pa]
signals:
  inlet_temperature: 298.15
  temperature:                                                          # T_ic [K]
    der: (inlet_temperature - eps*(inlet_temperature - T_cool) - temperature)/tau
    initial: T_cool
  pressure: volume.e
elements:
  volume: {type: '0'}
  air:    {type: C, effort: "R_air*temperature*q/V_b", q0: p_start*V_b/(R_air*T_cool)}
bonds:
  - [volume, air]
ports:
  inlet:  {element: volume, domain: gas}
  outlet: {element: volume, domain: gas}
simulation: {t_end: 1}
