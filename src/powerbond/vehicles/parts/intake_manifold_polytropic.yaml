# Intake manifold, polytropic (seed 003 eqs. 1-3, Deur et al.): pressure and temperature from the
# mass and energy balances of the manifold air with convective heat exchange with its walls,
#   dp/dt = kappa R / V (W_i T_a - W_o T + Q / c_p)
#   dT/dt = R T / (p V) [kappa (W_i T_a - W_o T) - T (W_i - W_o) + Q / c_v]
#   Q = h A_w (T_w - T),  h A_w = K_h ((W_i + W_o) / 2)^0.75
# Written with the air mass m = p V / (R T) as the C's q (dm/dt = W_i - W_o, so the first equation
# follows from the second) and T as a signal state. K_h = 0 is the adiabatic manifold; a large K_h
# holds T at the wall's T_w (isothermal). Signal input: inflow W_i [kg/s] (the throttle's flow).
name: intake_manifold_polytropic
parameters:
  V_m: 0.0025       # volume [m^3]
  R_air: 287.05     # [J/(kg K)]
  kappa: 1.4        # c_p / c_v
  c_v: 717.5        # [J/(kg K)]
  T_a: 298.15       # temperature of the air coming in [K]
  T_w: 320          # wall temperature [K]
  K_h: 200          # h A_w per (mean flow)^0.75 [W/K / (kg/s)^0.75]
  p_start: 40000    # pressure at t = 0 [Pa]
  T_start: 310      # temperature at t = 0 [K]
signals:
  inflow: 0                                            # W_i [kg/s]
  outflow: inflow - air.f                              # W_o = W_i - dm/dt [kg/s]
  pressure: plenum.e
  heat: K_h*abs((inflow + outflow)/2)**0.75*(T_w - temperature)                                 # Q [W]
  temperature:
    der: "(kappa*(inflow*T_a - outflow*temperature) - temperature*(inflow - outflow) + heat/c_v)/max(air.q, 1.0e-9)"
    initial: T_start
elements:
  plenum: {type: '0'}
  air:    {type: C, effort: "R_air*temperature*q/V_m", q0: p_start*V_m/(R_air*T_start)}   # p = m R T / V
bonds:
  - [plenum, air]
ports:
  inlet:  {element: plenum, domain: gas}
  outlet: {element: plenum, domain: gas}
simulation: {t_end: 1}
