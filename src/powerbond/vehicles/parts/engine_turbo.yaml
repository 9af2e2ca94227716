# Turbocharged mean-value spark-ignition engine (seed 002 §2.4 and its Fig. 7: compressor,
# intercooler, throttle, plenum, cylinders, exhaust manifold, turbine with wastegate), each its own
# part: turbocharger.yaml → intercooler.yaml → throttle_valve.yaml → intake_manifold.yaml →
# cylinders.yaml (seed 000's filling, combustion and friction) → an exhaust manifold
# (intake_manifold.yaml's gas law at T_x) → the turbine. Sized to seed 002's 1.8 L, 160 kW,
# 225 N m engine; the seed gives no map, so the turbocharger's numbers are typical ones
# (docs/turbocharger.md).
#   exhaust    W_x = W_air + W_fuel into the exhaust manifold, at
#              T_3 = T_m + x_exh Q_LHV W_fuel / (c_pe W_x)   (x_exh: the fuel's heat leaving as exhaust enthalpy)
#   back pressure: the crank pushes the exhaust out against p_3: T_bp = V_d (p_3 - p_4) / (4 pi) [N m]
#   boost      the wastegate held by a PI to the target p_b* = p_0 + pedal (p_boost_max(w) - p_0):
#              u = clamp(1/2 - k_wg (p_b* - p_b) - k_wg_i ∫(p_b* - p_b) dt, 0, 1) (anti-windup)
#   recirculation valve: open r = clamp((p_b - p_m - dp_r) / dp_r, 0, 1) when the throttle shuts on boost
#   idle       engine.yaml's PI on the bypass air
#   rev limiter the fuel cut above w_limit, back below w_limit - dw_limit (an event; the cylinders
#              then take in air and burn nothing)
# Signal input: throttle (0..1, the pedal; the plate follows it). Outputs (signals): w [rad/s],
# manifold_pressure, boost_pressure, exhaust_pressure [Pa], turbo_speed [rad/s], air_rate,
# fuel_rate [kg/s], fuel_used [kg], exhaust_temperature [K], wastegate (0..1).
name: engine_turbo
parameters:
  V_d: 0.0018       # displacement [m^3] (seed 002: 1.8 L)
  eta_v: 0.95       # volumetric efficiency
  J_e: 0.16         # crankshaft, flywheel, pistons [kg m^2]
  D_throttle: 0.060 # throttle bore [m]
  A_idle_max: 4.0e-5  # idle bypass area fully open [m^2]
  w_idle: 83.8      # idle speed target [rad/s] (800 rpm)
  k_idle: 2.0e-6    # [m^2 s/rad]
  k_idle_i: 4.0e-6  # [m^2/rad]
  p_0: 101325       # ambient [Pa]
  p_4: 104000       # the turbine's outlet [Pa]
  k_wg: 2.0e-5      # wastegate PI [1/Pa]
  k_wg_i: 2.0e-4    # [1/(Pa s)]
  dp_r: 20000       # the recirculation valve opens above this boost over the manifold [Pa]
  x_exh: 0.38       # the fuel's heat leaving as the exhaust's enthalpy (typical at full load)
  Q_LHV: 43.4e6     # [J/kg]
  c_pe: 1150        # exhaust gas [J/(kg K)]
  T_m: 320          # intake manifold air [K]
  V_m: 0.002        # intake manifold [m^3]
  V_x: 0.0015       # exhaust manifold [m^3]
  T_x: 1000         # exhaust manifold gas, for its gas law [K]
  K_t: 2.5e-5       # the turbine's Stodola constant [kg/s sqrt(K)/Pa]
  CdA_wg: 1.2e-3    # wastegate fully open [m^2]
  w_limit: 754.0    # the rev limiter cuts the fuel above 7200 rpm [rad/s]
  dw_limit: 21.0    # and gives it back 200 rpm lower [rad/s]
tables:   # the boost target at full pedal over the engine speed [Pa]: flat to 4500 rpm, then rising
          # so the torque holds to the rated speed (calibrated to seed 002's 225 N m and 160 kW)
  boost_max: {x: [0, 471.2, 733.0], values: [149000, 149000, 160000]}
signals:
  throttle: 0
  w: core.w
  manifold_pressure: manifold.pressure
  boost_pressure: cooler.pressure
  exhaust_pressure: exhaust_manifold.pressure
  turbo_speed: turbo.speed
  air_rate: core.air_rate
  fuel_rate: core.fuel_rate
  fuel_used: core.fuel_used
  exhaust_temperature: T_m + x_exh*Q_LHV*fuel_rate/(c_pe*max(air_rate + fuel_rate, 1.0e-6))
  boost_target: p_0 + clamp(throttle, 0, 1)*(boost_max(w) - p_0)
  boost_error: boost_target - boost_pressure
  wastegate_demand: 0.5 - k_wg*boost_error - k_wg_i*boost_integral
  boost_integral:
    der: "0 if (wastegate_demand <= 0 and boost_error > 0) or (wastegate_demand >= 1 and boost_error < 0) else boost_error"
  wastegate: clamp(wastegate_demand, 0, 1)
  bypass_demand: k_idle*(w_idle - w) + k_idle_i*idle_error + 0.5*A_idle_max
  idle_error:
    der: "0 if (bypass_demand >= A_idle_max and w < w_idle) or (bypass_demand <= 0 and w > w_idle) else w_idle - w"
submodels:
  turbo:         {file: turbocharger.yaml, parameters: {p_0: p_0, p_4: p_4, K_t: K_t, CdA_wg: CdA_wg},
                  signals: {exhaust_temperature: exhaust_temperature, wastegate: wastegate,
                            recirculation: "clamp((boost_pressure - manifold_pressure - dp_r)/dp_r, 0, 1)"}}
  cooler:        {file: intercooler.yaml, signals: {inlet_temperature: turbo.compressor_outlet_temperature}}
  throttle_body: {file: throttle_valve.yaml, parameters: {D: D_throttle},
                  signals: {throttle: throttle, bypass: "clamp(bypass_demand, 0, A_idle_max)",
                            upstream_pressure: boost_pressure, upstream_temperature: cooler.temperature}}
  manifold:      {file: intake_manifold.yaml, parameters: {V_m: V_m, T_m: T_m}}
  core:          {file: cylinders.yaml, parameters: {V_d: V_d, eta_v: eta_v, J_e: J_e, Q_LHV: Q_LHV},
                  signals: {manifold_temperature: manifold.temperature,
                            fuel_supply: "core.filling_valves.f/core.AFR*(1 - limited)"}}
  exhaust_manifold: {file: intake_manifold.yaml, parameters: {V_m: V_x, T_m: T_x, p_start: p_4}}
discrete:
  limited: 0
events:
  limit:   {when: w - w_limit, if: limited < 0.5, do: {limited: 1}}
  limit_at_start: {when: 0.001 - t, direction: falling, if: w > w_limit, do: {limited: 1}}
  unlimit: {when: w_limit - dw_limit - w, if: limited > 0.5, do: {limited: 0}}
elements:
  cylinder_exhaust: {type: Sf, flow: air_rate + fuel_rate}       # [kg/s] into the exhaust manifold
  crankshaft:   {type: '1'}
  back_pressure: {type: MSe, effort: V_d*(exhaust_pressure - p_4)/(4*pi)}   # [N m], a load
bonds:
  - [turbo.compressor_outlet, cooler.inlet]
  - [cooler.outlet, throttle_body.inlet]
  - [throttle_body.outlet, manifold.inlet]
  - [manifold.outlet, core.intake]
  - [cylinder_exhaust, exhaust_manifold.inlet]
  - [exhaust_manifold.outlet, turbo.turbine_inlet]
  - [core.shaft, crankshaft]
  - [crankshaft, back_pressure]
ports:
  shaft: {element: crankshaft, domain: rotational}
simulation: {t_end: 5, method: ros2, dt: 0.001}
