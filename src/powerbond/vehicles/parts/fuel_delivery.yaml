# The fuel delivery system of seed 000 ch. 2 (docs/fuel-system.md) as a part: tank, pump, supply
# pipe, pulsation damper, a rail of four segments with four sequential injectors, the diaphragm
# pressure regulator and the return pipe, the hydraulic parts of parts/fuel/ wired exactly as in
# examples/fuel_system.yaml (tests/test_engine_fuel.py checks that the two graphs are the same).
# Pressures are gauge [Pa], flows volume flows [m^3/s].
# Signal inputs (from the engine, engine_fuel.yaml):
#   w         engine speed [rad/s]; the crank angle is integrated here, d theta_c/dt = w 180/pi [deg]
#   air_rate  the air flow the ECU reads [kg/s]; the pulse width theta_ON = 360 air_rate / (n_s AFR m_inj)
#             crank degrees per injection (seed eq. 2-14)
#   manifold  manifold pressure above atmosphere [Pa] (the injectors' back pressure, the regulator's reference)
# Outputs (signals): injected_mass_rate = rho Σ Q_inj [kg/s] and its integral injected_mass [kg],
# rail_dp [Pa], return_flow, supply_flow, injected [m^3/s]. Alone it idles as the example's first
# second does: 800 rpm, 3 g/s of air, 35 kPa absolute in the manifold.
name: fuel_delivery
parameters:
  AFR: 14.7         # stoichiometric air-fuel ratio the ECU aims at
  n_s: 2            # injections per crank revolution (four cylinders, four strokes)
  rho: 745          # gasoline density [kg/m^3]
  Q_static: 3.0e-6  # injector static flow at 300 kPa [m^3/s] (180 cm^3/min): the ECU's calibration
  m_inj: rho*Q_static          # the ECU's injector mass flow [kg/s]
  crank_0: 90       # crank angle at t = 0 [deg]
  P_ref_0: -66325   # manifold pressure at t = 0 [Pa above atmosphere] (the regulator's rest lift)
signals:
  w: 800*pi/30      # engine speed [rad/s]
  air_rate: 3.0e-3  # air flow the ECU reads [kg/s]
  manifold: -66325  # manifold pressure above atmosphere [Pa]
  crank: {der: w*180/pi, initial: crank_0}          # crank angle theta_c [deg]
  theta_on: 360*air_rate/(n_s*AFR*m_inj)            # seed eq. 2-14: crank degrees per injection
  rail_dp: regulator.chamber.e - manifold           # pressure across the injectors [Pa]
  supply_flow: supply.column.f                      # flow out of the supply pipe [m^3/s]
  return_flow: regulator.outflow.f                  # fuel back to the tank through the regulator [m^3/s]
  injected: inj1.valve.f + inj2.valve.f + inj3.valve.f + inj4.valve.f   # fuel to the engine [m^3/s]
  injected_mass_rate: rho*injected                  # [kg/s]
  injected_mass: {der: injected_mass_rate}          # fuel delivered since t = 0 [kg]
submodels:
  tank:      {file: fuel/tank.yaml}
  pump:      {file: fuel/pump.yaml}
  supply:    {file: fuel/pipe.yaml, parameters: {l: 4.0, D: 0.008}}
  damper:    {file: fuel/damper.yaml}
  rail1:     {file: fuel/rail_segment.yaml}
  rail2:     {file: fuel/rail_segment.yaml}
  rail3:     {file: fuel/rail_segment.yaml}
  rail4:     {file: fuel/rail_segment.yaml}
  inj1:      {file: fuel/injector.yaml, parameters: {theta_B: 180}, signals: {crank: crank, theta_on: theta_on, manifold: manifold}}
  inj2:      {file: fuel/injector.yaml, parameters: {theta_B: 720}, signals: {crank: crank, theta_on: theta_on, manifold: manifold}}
  inj3:      {file: fuel/injector.yaml, parameters: {theta_B: 360}, signals: {crank: crank, theta_on: theta_on, manifold: manifold}}
  inj4:      {file: fuel/injector.yaml, parameters: {theta_B: 540}, signals: {crank: crank, theta_on: theta_on, manifold: manifold}}
  regulator: {file: fuel/regulator.yaml, parameters: {P_ref_0: P_ref_0}, signals: {reference: manifold}}
  back:      {file: fuel/pipe.yaml, parameters: {l: 4.0, D: 0.006}}
bonds:
  - [tank.outlet, pump.inlet]
  - [pump.outlet, supply.inlet]
  - [supply.outlet, damper.inlet]
  - [damper.outlet, rail1.inlet]
  - [rail1.injector, inj1.rail]
  - [rail1.outlet, rail2.inlet]
  - [rail2.injector, inj2.rail]
  - [rail2.outlet, rail3.inlet]
  - [rail3.injector, inj3.rail]
  - [rail3.outlet, rail4.inlet]
  - [rail4.injector, inj4.rail]
  - [rail4.outlet, regulator.inlet]
  - [regulator.outlet, back.inlet]
  - [back.outlet, tank.inlet]
simulation: {t_end: 1, method: euler-si, dt: 1.0e-5, output_dt: 0.0002}
