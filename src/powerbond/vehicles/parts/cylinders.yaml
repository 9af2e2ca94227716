# Cylinders and crankshaft of a four-stroke spark-ignition engine (seed 000 §3.2.2, eqs. 3-4 to 3-9):
#   filling     m_cyl = eta_v p_m V_d w / (4 pi R T_m)                 speed-density
#   combustion  T_i = eta_i Q_LHV m_f / w,  m_f = m_cyl / AFR,  eta_i = 0.558 (1 - 2.092 w^-0.36) - 0.015
#   crankshaft  J_e dw/dt = T_i - T_f - T_load,  T_f = V_d/(4 pi) (0.456 w^2 + 143.24 w + 9.7e4)
#               (FMEP [Pa], pumping and rubbing friction and accessories, seed eq. 3-9)
# Signal inputs: manifold_temperature [K]; fuel_supply [kg/s], the fuel the cylinders take in and burn
# (default m_cyl / AFR, a stoichiometric charge; engine_fuel.yaml gives it the injected fuel through
# the port-wall film).
name: cylinders
parameters:
  V_d: 0.001998     # displacement [m^3]
  R_air: 287.05
  eta_v: 0.95       # volumetric efficiency: puts the full-load curve on the Optra 2.0 rating (171 N m at 4000 rpm, 89 kW at 5400 rpm)
  AFR: 14.7         # stoichiometric air-fuel ratio
  Q_LHV: 43.4e6     # lower heating value [J/kg]
  J_e: 0.18         # crankshaft, flywheel, pistons [kg m^2]
  w_min: 10         # below this speed the indicated torque is that at w_min [rad/s]
  w_start: 83.8     # speed at t = 0 [rad/s]
signals:
  manifold_temperature: 310
  w: crank.f                                        # engine speed [rad/s]
  air_rate: filling_valves.f                        # [kg/s]
  fuel_supply: filling_valves.f/AFR                 # [kg/s]
  fuel_rate: fuel_supply                            # the fuel burned [kg/s]
  fuel_used: {der: fuel_rate}                       # [kg]
  eta_i: 0.558*(1 - 2.092*max(w, w_min)**-0.36) - 0.015
elements:
  filling:   {type: '1'}
  filling_valves: {type: R, flow: "eta_v*e*V_d*max(w, 0)/(4*pi*R_air*manifold_temperature)"}
  exhaust:   {type: Se, effort: 0}
  crank:     {type: '1'}
  inertia:   {type: I, inertia: J_e, p0: J_e*w_start}
  combustion: {type: MSe, effort: "eta_i*Q_LHV*fuel_rate/max(w, w_min)"}
  friction:  {type: R, effort: "V_d/(4*pi)*(0.456*f*abs(f) + 143.24*f + 9.7e4*tanh(f/1.0))"}
bonds:
  - [filling, filling_valves]
  - [filling, exhaust]
  - [combustion, crank]
  - [crank, inertia]
  - [crank, friction]
ports:
  intake: {element: filling, domain: gas}
  shaft:  {element: crank, domain: rotational}
simulation: {t_end: 1}
