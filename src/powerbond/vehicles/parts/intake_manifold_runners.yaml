# Intake manifold, three-state polytropic with backflow (seed 003 §IV and its ref. [17]): the plenum
# (volume V_p, wall T_wp) and the equivalent volume of the runners (V_r, wall T_wr) as two ideal-gas
# control volumes at one pressure p (the pressure drop across the manifold neglected, p_p = p_r).
# Flows: W_i from the throttle into the plenum at T_a; W_pr from the plenum into the runners at T_p;
# W_o out of the runners into the ports at T_r; the backflow W_bf from the cylinders into the runners
# at T_bf. The outlet port's bond carries the net port flow W_n = W_o - W_bf (what a speed-density
# filling law draws); the backflow is a circulation, out of the cylinders at T_bf and back at T_r.
# Balances, c_p = kappa c_v, each volume's internal energy c_v m T = c_v p V / R:
#   dm_p/dt = W_i - W_pr                      (c_v V_p/R) dp/dt = c_p (W_i T_a - W_pr T_p) + Q_p
#   dm_r/dt = W_pr + W_bf - W_o               (c_v V_r/R) dp/dt = c_p (W_pr T_p + W_bf T_bf - W_o T_r) + Q_r
# Their sum is seed eq. (1) with V = V_p + V_r and the seed's W_o T_o -> W_o T_r - W_bf T_bf:
#   dp/dt = kappa R / V (W_i T_a + W_bf T_bf - W_o T_r + (Q_p + Q_r) / c_p)
# and the plenum's energy balance with this dp/dt gives the internal flow (algebraic, no state):
#   W_pr = (W_i T_a + Q_p / c_p - V_p / (kappa R) dp/dt) / T_p
# The temperatures, seed eq. (2) for each volume (m_p = p V_p / (R T_p), m_r = p V_r / (R T_r)):
#   dT_p/dt = [kappa (W_i T_a - W_pr T_p) - T_p (W_i - W_pr) + Q_p / c_v] / m_p
#   dT_r/dt = [kappa (W_pr T_p + W_bf T_bf - W_o T_r) - T_r (W_pr + W_bf - W_o) + Q_r / c_v] / m_r
# Wall heat, seed eq. (3) per volume: Q_p = h_p (T_wp - T_p), Q_r = h_r (T_wr - T_r),
#   h_p = K_hp Wbar^0.75,  h_r = K_hr (Wbar + W_bf)^0.75,  Wbar = (W_i + W_n) / 2,
# each the seed's h = K_h ((W_in + W_out)/2)^0.75 with the internal flow W_pr in the mean replaced by
# the manifold's throughflow (W_pr depends on Q_p and Q_r: it would close an algebraic loop); the two
# are equal in steady state (W_pr = W_i = W_n) and differ in a transient by (dm_p/dt)/2.
# Written with the total air mass m = m_p + m_r as the C's q: dm/dt = W_i - W_n = air.f, so
#   p = R m / (V_p / T_p + V_r / T_r)   and the port's net flow W_n = W_i - dm/dt = inflow - air.f,
# with T_p and T_r as signal states (three states: m, T_p, T_r). K_hp = K_hr = 0 is adiabatic.
# Signal inputs: inflow W_i [kg/s] (the throttle's flow), backflow W_bf [kg/s] (default 0).
# Swaps for intake_manifold_polytropic.yaml: the same ports, `inflow`, `pressure`, `outflow` (the net
# port flow) and `temperature` (the runners', the charge's temperature at the ports).
name: intake_manifold_runners
parameters:
  V_p: {value: 0.0017, unit: m^3, description: "plenum volume (chosen; with V_r the 2.5 L of intake_manifold_polytropic.yaml)"}
  V_r: {value: 0.0008, unit: m^3, description: "equivalent volume of the four runners (chosen: about 4 x 30 mm bore x 0.28 m)"}
  R_air: {value: 287.05, unit: J/(kg K)}
  kappa: 1.4        # c_p / c_v
  c_v: {value: 717.5, unit: J/(kg K)}
  T_a: {value: 298.15, unit: K, description: "temperature of the air coming in through the throttle"}
  T_wp: {value: 320, unit: K, description: "plenum wall temperature (chosen, as T_w of the two-state part)"}
  T_wr: {value: 340, unit: K, description: "runner wall temperature (chosen: the runners are bolted to the hot head)"}
  K_hp: {value: 80, unit: W/K/(kg/s)^0.75, description: "plenum h A_w per (mean flow)^0.75 (chosen)"}
  K_hr: {value: 120, unit: W/K/(kg/s)^0.75, description: "runner h A_w per (mean flow)^0.75 (chosen: K_hp + K_hr = K_h = 200 of the two-state part)"}
  T_bf: {value: 500, unit: K, description: "temperature of the backflow, hot exhaust-diluted charge (chosen, not the seed's: it gives none)"}
  p_start: {value: 40000, unit: Pa, description: "pressure at t = 0"}
  T_p_start: {value: 310, unit: K, description: "plenum temperature at t = 0"}
  T_r_start: {value: 310, unit: K, description: "runner temperature at t = 0"}
signals:
  inflow: 0                                            # W_i [kg/s]
  backflow: 0                                          # W_bf [kg/s] (a typical part-load value: a few per cent of W_n)
  outflow: inflow - air.f                              # W_n = W_o - W_bf = W_i - dm/dt, the net port flow [kg/s]
  port_flow: outflow + backflow                        # W_o, out of the runners at T_r [kg/s]
  pressure: plenum.e                                   # p = p_p = p_r [Pa]
  temperature: runner_temperature                      # at the ports [K]
  mean_flow: abs((inflow + outflow)/2)                 # Wbar [kg/s]
  plenum_heat: K_hp*mean_flow**0.75*(T_wp - plenum_temperature)                 # Q_p [W]
  runner_heat: K_hr*abs(mean_flow + backflow)**0.75*(T_wr - runner_temperature)  # Q_r [W]
  pressure_rate: kappa*R_air/(V_p + V_r)*(inflow*T_a + backflow*T_bf - port_flow*runner_temperature + (plenum_heat + runner_heat)/(kappa*c_v))   # dp/dt [Pa/s]
  internal_flow: (inflow*T_a + plenum_heat/(kappa*c_v) - V_p*pressure_rate/(kappa*R_air))/plenum_temperature   # W_pr [kg/s]
  plenum_mass: pressure*V_p/(R_air*plenum_temperature)     # m_p [kg]
  runner_mass: pressure*V_r/(R_air*runner_temperature)     # m_r [kg]
  plenum_temperature:
    der: "(kappa*(inflow*T_a - internal_flow*plenum_temperature) - plenum_temperature*(inflow - internal_flow) + plenum_heat/c_v)/max(plenum_mass, 1.0e-12)"
    initial: T_p_start
  runner_temperature:
    der: "(kappa*(internal_flow*plenum_temperature + backflow*T_bf - port_flow*runner_temperature) - runner_temperature*(internal_flow + backflow - port_flow) + runner_heat/c_v)/max(runner_mass, 1.0e-12)"
    initial: T_r_start
elements:
  plenum: {type: '0'}
  air:    {type: C, effort: "R_air*q/(V_p/plenum_temperature + V_r/runner_temperature)",
           q0: p_start*(V_p/T_p_start + V_r/T_r_start)/R_air}    # p = R m / (V_p/T_p + V_r/T_r)
bonds:
  - [plenum, air]
ports:
  inlet:  {element: plenum, domain: gas}
  outlet: {element: plenum, domain: gas}
simulation: {t_end: 1}
