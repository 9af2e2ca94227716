# Mean-value spark-ignition engine (seed 000 §3.2.2 and §3.2.3): throttle body, isothermal intake
# manifold, speed-density cylinder filling, combustion into indicated torque, crankshaft with its
# inertia and the friction correlation of seed 000 eq. 3-9. The air path is a pseudo-bond graph
# (effort: pressure [Pa], flow: air mass flow [kg/s]), as in the seed; the crankshaft is rotational
# (torque [N m], speed [rad/s]).
#   throttle   m_th = C_d A(u) p_0 / sqrt(R T_0) Psi(p_m / p_0)          compressible orifice, choked below 0.528
#   manifold   p_m = p_ref (m R T_ref / (p_ref V_m))^n,  T_m = T_ref (p_m / p_ref)^((n-1)/n)   polytropic
#              (a C whose q is the air mass): n = 1 isothermal at T_ref, n = gamma adiabatic, between them
#              the polytropic manifold with heat exchange with its walls (seed 003 eqs. 1-3)
#   cylinders  m_cyl = eta_v p_m V_d w / (4 pi R T_m)                   speed-density, four strokes
#   combustion T_i = eta_i Q_LHV m_f / w,  m_f = m_cyl / AFR,  eta_i = 0.558 (1 - 2.092 w^-0.36)
#   friction   T_f = V_d / (4 pi) (0.456 w^2 + 143.24 w + 9.7e4)          seed eq. 3-9 (FMEP [Pa])
# Signal input: throttle (0..1). Idle: a PI on engine speed opens the idle bypass air.
name: engine
parameters:
  V_d: 0.001998     # displacement [m^3] (2.0 L)
  V_m: 0.0025       # intake manifold volume [m^3]
  R_air: 287.05     # gas constant of dry air [J/(kg K)]
  gamma: 1.4        # adiabatic index of air
  T_0: 298.15       # ambient temperature [K]
  T_m: 310          # manifold air temperature at p_ref [K]
  n_poly: 1.0       # polytropic index of the manifold: 1 isothermal, 1.4 adiabatic
  p_ref: 101325     # reference state of the polytropic law [Pa]
  p_0: 101325       # ambient pressure [Pa]
  D_th: 0.060       # throttle bore [m]
  C_d: 0.8          # throttle discharge coefficient
  A_idle_max: 4.0e-5  # idle bypass area, fully open [m^2]
  eta_v: 0.85       # volumetric efficiency
  AFR: 14.7         # stoichiometric air-fuel ratio
  Q_LHV: 43.4e6     # lower heating value of gasoline [J/kg]
  J_e: 0.18         # crankshaft, flywheel and pistons [kg m^2]
  w_idle: 83.8      # idle speed target [rad/s] (800 rpm)
  k_idle: 2.0e-6    # idle controller proportional gain [m^2 s/rad]
  k_idle_i: 4.0e-6  # idle controller integral gain [m^2/rad]
  w_min: 10         # speed below which the indicated torque is that of w_min [rad/s]
  p_start: 40000    # manifold pressure at t = 0 [Pa]
  w_start: 83.8     # engine speed at t = 0 [rad/s]
  A_th: pi*D_th**2/4                 # throttle bore area [m^2]
  pr_crit: (2/(gamma + 1))**(gamma/(gamma - 1))     # 0.528: choked below
signals:
  throttle: 0                                       # pedal position 0..1 (signal input)
  w: crank.f                                        # engine speed [rad/s]
  bypass_demand: k_idle*(w_idle - w) + k_idle_i*idle_error + 0.5*A_idle_max               # [m^2]
  idle_error:                                       # ∫ (w_idle - w) dt [rad], held while the bypass is saturated
    der: "0 if (bypass_demand >= A_idle_max and w < w_idle) or (bypass_demand <= 0 and w > w_idle) else w_idle - w"
  bypass: clamp(bypass_demand, 0, A_idle_max)                                                # [m^2]
  area: A_th*(1 - cos(pi/2*clamp(throttle, 0, 1))) + bypass                                  # [m^2]
  manifold_pressure: manifold.e                     # [Pa]
  manifold_temperature: T_m*abs(manifold.e/p_ref)**((n_poly - 1)/n_poly)   # [K]
  air_rate: cylinders.f                             # air into the cylinders [kg/s]
  fuel_rate: cylinders.f/AFR                        # [kg/s]
  fuel_used: {der: fuel_rate}                       # ∫ fuel_rate dt [kg]
  eta_i: 0.558*(1 - 2.092*max(w, w_min)**-0.36)     # indicated efficiency
elements:
  ambient:   {type: Se, effort: p_0}
  intake:    {type: '1'}
  throttle_body:
    type: R
    flow: >-
      sign(e)*C_d*area*p_0/sqrt(R_air*T_0)*(sqrt(gamma*(2/(gamma + 1))**((gamma + 1)/(gamma - 1)))
      if (p_0 - abs(e))/p_0 <= pr_crit
      else sqrt(2*gamma/(gamma - 1)*max(((p_0 - abs(e))/p_0)**(2/gamma) - ((p_0 - abs(e))/p_0)**((gamma + 1)/gamma), 0)))
  plenum:    {type: '0'}
  manifold:                                          # q: air mass [kg]
    type: C
    effort: p_ref*sign(q)*abs(q*R_air*T_m/(p_ref*V_m))**n_poly   # odd in q: smooth through an empty manifold
    q0: p_ref*V_m/(R_air*T_m)*(p_start/p_ref)**(1/n_poly)
  filling:   {type: '1'}
  cylinders: {type: R, flow: "eta_v*e*V_d*max(w, 0)/(4*pi*R_air*manifold_temperature)"}
  exhaust:   {type: Se, effort: 0}
  crank:     {type: '1'}
  inertia:   {type: I, inertia: J_e, p0: J_e*w_start}
  combustion: {type: MSe, effort: "eta_i*Q_LHV*cylinders.f/AFR/max(w, w_min)"}
  friction:  {type: R, effort: "V_d/(4*pi)*(0.456*f*abs(f) + 143.24*f + 9.7e4*tanh(f/1.0))"}
bonds:
  - [ambient, intake]
  - [intake, throttle_body]
  - [intake, plenum]
  - [plenum, manifold]
  - [plenum, filling]
  - [filling, cylinders]
  - [filling, exhaust]
  - [combustion, crank]
  - [crank, inertia]
  - [crank, friction]
ports:
  shaft: {element: crank, domain: rotational}
simulation: {t_end: 5, method: rk4, dt: 0.001}
