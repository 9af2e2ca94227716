# The mean-value spark-ignition engine of engine.yaml with its fuel delivery system (issue: injector
# flow from the engine's fuel demand, rail pressure back to injector flow). Same port, signal input,
# parameters and outputs as engine.yaml, so it fills the sedan's engine slot
# (`--part engine=engine_fuel`), but the cylinders burn the fuel the injectors deliver
# (docs/fuel-system.md, "The fuel system in the engine"):
#   ECU          theta_ON = 360 air_rate / (n_s AFR rho Q_static)   (seed eq. 2-14, fuel_delivery.yaml)
#   injectors    Q = C_d A_v sqrt(2 (P_R - P_man) / rho) while open, m_inj = rho Σ Q (the rail pressure acts back)
#   wall film    dm_film/dt = X m_inj - m_film / tau_f                 (Aquino's X-tau wall-wetting model)
#   induction    dm_port/dt = (1 - X) m_inj + m_film / tau_f - m_port / tau_c,  tau_c = 4 pi / w
#                (the fuel waiting in the port for its intake stroke: a first-order lag of one engine
#                cycle, which also smooths the four injection pulses per cycle)
#   cylinders    fuel_supply = m_port / tau_c, burned as in cylinders.yaml: T_i = eta_i Q_LHV m_f / w
# The ECU reads the cylinders' air flow (speed-density) and assumes the injectors' static flow at
# 300 kPa; it has no wall-wetting compensation and no lambda feedback. fuel_rate and fuel_used are
# the fuel burned (what the energy ledger books as fuel energy); injected_rate is what the injectors
# delivered. The fuel path's lag costs engine.yaml's idle PI its phase margin (it limit-cycles
# between 54 and 131 rad/s under a 20 N m load), so the idle controller here also feeds back the
# crankshaft's acceleration (k_idle_d); above idle the bypass is shut and the controller idle.
# Step: semi-implicit Euler; 10 us resolves the rail's hydraulics as examples/fuel_system.yaml does,
# the engine's fuel, torque and speed are the same at 0.1 ms (1e-4 relative) and within 1 % at the
# sedan's own 20 ms (the injector events cut the steps).
name: engine_fuel
parameters:
  V_d: 0.001998     # displacement [m^3] (the cylinders')
  eta_v: 0.95       # volumetric efficiency (the cylinders')
  J_e: 0.18         # crankshaft, flywheel, pistons [kg m^2]
  D_throttle: 0.060 # throttle bore [m]
  A_idle_max: 4.0e-5  # idle bypass area fully open [m^2]
  w_idle: 83.8      # idle speed target [rad/s] (800 rpm)
  k_idle: 2.0e-6    # [m^2 s/rad]
  k_idle_i: 4.0e-6  # [m^2/rad]
  k_idle_d: 4.0e-7  # on the crankshaft's acceleration [m^2 s^2/rad] (engine.yaml has none)
  p_atm: 101325     # atmospheric pressure [Pa]: the fuel system's pressures are above it
  p_start: 40000    # manifold pressure at t = 0 [Pa] (the manifold's)
  w_start: 83.8     # engine speed at t = 0 [rad/s] (the cylinders')
  X: 0.25           # share of the injected fuel that wets the port wall
  tau_f: 0.2        # evaporation time constant of the wall film [s]
  theta_ind: 720    # induction lag as crank angle: one engine cycle [deg]
  w_min: 10         # below this speed the induction lag is that at w_min [rad/s]
  fuel_start: eta_v*p_start*V_d*w_start/(4*pi*core.R_air*manifold.T_m)/core.AFR   # the demand at t = 0 [kg/s]
signals:
  throttle: 0
  w: core.w
  manifold_pressure: manifold.pressure
  air_rate: core.air_rate
  fuel_rate: core.fuel_rate                         # the fuel burned [kg/s]
  fuel_used: core.fuel_used                         # [kg]
  injected_rate: fuel.injected_mass_rate            # the fuel the injectors deliver [kg/s]
  rail_dp: fuel.rail_dp                             # pressure across the injectors [Pa]
  demand: air_rate/core.AFR                         # the ECU's fuel demand [kg/s]
  tau_c: theta_ind*pi/180/max(w, w_min)             # the induction lag [s]
  film: {der: X*injected_rate - film/tau_f, initial: X*tau_f*fuel_start}                     # [kg]
  port: {der: (1 - X)*injected_rate + film/tau_f - port/tau_c, initial: theta_ind*pi/180/w_start*fuel_start}   # [kg]
  bypass_demand: k_idle*(w_idle - w) + k_idle_i*idle_error - k_idle_d*core.inertia.e/J_e + 0.5*A_idle_max
  idle_error:
    der: "0 if (bypass_demand >= A_idle_max and w < w_idle) or (bypass_demand <= 0 and w > w_idle) else w_idle - w"
submodels:
  throttle_body: {file: throttle_body.yaml, parameters: {D: D_throttle}, signals: {throttle: throttle, bypass: "clamp(bypass_demand, 0, A_idle_max)"}}
  manifold:      {file: intake_manifold.yaml, parameters: {p_start: p_start}}
  core:          {file: cylinders.yaml, parameters: {V_d: V_d, eta_v: eta_v, J_e: J_e, w_start: w_start},
                  signals: {manifold_temperature: manifold.temperature, fuel_supply: port/tau_c}}
  fuel:          {file: fuel_delivery.yaml, parameters: {P_ref_0: p_start - p_atm},
                  signals: {w: core.w, air_rate: core.air_rate, manifold: manifold.pressure - p_atm}}
bonds:
  - [throttle_body.outlet, manifold.inlet]
  - [manifold.outlet, core.intake]
ports:
  shaft: {element: core.shaft, domain: rotational}
simulation: {t_end: 2, method: euler-si, dt: 1.0e-5, output_dt: 0.001}
