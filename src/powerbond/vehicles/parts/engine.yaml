# Mean-value spark-ignition engine (seed 000 §3.2.2): throttle body → intake manifold → cylinders
# and crankshaft, each its own part, with an idle-speed controller that opens the bypass air:
#   A_bypass = clamp(k_p (w_idle - w) + k_i ∫(w_idle - w) dt + A_max/2, 0, A_max)
# (the integral is held while the bypass is saturated). Signal input: throttle (0..1).
# Outputs (signals): w [rad/s], manifold_pressure [Pa], air_rate, fuel_rate [kg/s], fuel_used [kg].
name: engine
parameters:
  V_d: 0.001998     # displacement [m^3] (the cylinders')
  eta_v: 0.95       # volumetric efficiency (the cylinders')
  J_e: 0.18         # crankshaft, flywheel, pistons [kg m^2]
  D_throttle: 0.060 # throttle bore [m]
  A_idle_max: 4.0e-5  # idle bypass area fully open [m^2]
  w_idle: 83.8      # idle speed target [rad/s] (800 rpm)
  k_idle: 2.0e-6    # [m^2 s/rad]
  k_idle_i: 4.0e-6  # [m^2/rad]
signals:
  throttle: 0
  w: core.w
  manifold_pressure: manifold.pressure
  air_rate: core.air_rate
  fuel_rate: core.fuel_rate
  fuel_used: core.fuel_used
  bypass_demand: k_idle*(w_idle - w) + k_idle_i*idle_error + 0.5*A_idle_max
  idle_error:
    der: "0 if (bypass_demand >= A_idle_max and w < w_idle) or (bypass_demand <= 0 and w > w_idle) else w_idle - w"
submodels:
  throttle_body: {file: throttle_body.yaml, parameters: {D: D_throttle}, signals: {throttle: throttle, bypass: "clamp(bypass_demand, 0, A_idle_max)"}}
  manifold:      {file: intake_manifold.yaml}
  core:          {file: cylinders.yaml, parameters: {V_d: V_d, eta_v: eta_v, J_e: J_e},
                  signals: {manifold_temperature: manifold.temperature}}
bonds:
  - [throttle_body.outlet, manifold.inlet]
  - [manifold.outlet, core.intake]
ports:
  shaft: {element: core.shaft, domain: rotational}
simulation: {t_end: 5, method: rk4, dt: 0.001}
