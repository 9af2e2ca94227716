# The fuel delivery system of seed 000 ch. 2 (docs/fuel-system.md): tank, pump, supply pipe,
# pulsation damper, a rail of four segments with four sequential injectors, the diaphragm pressure
# regulator and the return pipe, each a submodel of the part library's src/powerbond/vehicles/parts/fuel/.
# The same graph with the engine's signals as inputs is the part parts/fuel_delivery.yaml (the engine
# with its fuel system: parts/engine_fuel.yaml). Pressures are gauge [Pa], flows volume flows [m^3/s].
# The scenario: the pump starts at t = 0 into an empty-pressure system with the engine at idle, then
# a tip-in at t = 1 s (MAP, engine speed and MAF as inputs).
name: fuel_system
description: >
  Port-injected 2.0 L four-cylinder fuel delivery with a returning, manifold-referenced pressure
  regulator (seed 000 ch. 2). Start-up from zero rail pressure at idle, tip-in at 1 s.
parameters:
  p_atm: 101325     # atmospheric pressure [Pa]
  AFR: 14.7         # stoichiometric air-fuel ratio of gasoline
  n_s: 2            # injections per crank revolution (four cylinders, four strokes)
  rho: 745          # gasoline density [kg/m^3]
  Q_static: 3.0e-6  # injector static flow at 300 kPa [m^3/s] (180 cm^3/min)
  m_inj: rho*Q_static          # the ECU's injector mass flow [kg/s]
  MAP_0: 35000      # manifold pressure at t = 0 [Pa] (idle)
inputs:             # a representative idle → tip-in profile; CSV: --input map=examples/data/fuel_inputs.csv:map
  map: {t: [0, 1.0, 1.1, 2.0], values: [35000, 35000, 95000, 95000]}    # manifold absolute pressure [Pa]
  rpm: {t: [0, 1.0, 2.0], values: [800, 800, 2400]}                    # engine speed [rev/min]
  maf: {t: [0, 1.0, 1.2, 2.0], values: [3.0, 3.0, 25.0, 28.0]}          # mass air flow [g/s]
signals:
  crank: {der: 6*rpm, initial: 90}                  # crank angle theta_c [deg], d theta/dt = 6 RPM
  theta_on: 360*(maf/1000)/(n_s*AFR*m_inj)          # seed eq. 2-14: crank degrees per injection
  p_man: map - p_atm                                # manifold pressure above atmosphere [Pa]
  rail_dp: regulator.chamber.e - p_man              # pressure across the injectors [Pa]
  supply_flow: supply.column.f                      # flow out of the supply pipe [m^3/s]
  return_flow: regulator.outflow.f                  # fuel back to the tank through the regulator [m^3/s]
  injected: inj1.valve.f + inj2.valve.f + inj3.valve.f + inj4.valve.f   # fuel to the engine [m^3/s]
submodels:
  tank:      {file: ../src/powerbond/vehicles/parts/fuel/tank.yaml}
  pump:      {file: ../src/powerbond/vehicles/parts/fuel/pump.yaml}
  supply:    {file: ../src/powerbond/vehicles/parts/fuel/pipe.yaml, parameters: {l: 4.0, D: 0.008}}
  damper:    {file: ../src/powerbond/vehicles/parts/fuel/damper.yaml}
  rail1:     {file: ../src/powerbond/vehicles/parts/fuel/rail_segment.yaml}
  rail2:     {file: ../src/powerbond/vehicles/parts/fuel/rail_segment.yaml}
  rail3:     {file: ../src/powerbond/vehicles/parts/fuel/rail_segment.yaml}
  rail4:     {file: ../src/powerbond/vehicles/parts/fuel/rail_segment.yaml}
  inj1:      {file: ../src/powerbond/vehicles/parts/fuel/injector.yaml, parameters: {theta_B: 180}, signals: {crank: crank, theta_on: theta_on, manifold: p_man}}
  inj2:      {file: ../src/powerbond/vehicles/parts/fuel/injector.yaml, parameters: {theta_B: 720}, signals: {crank: crank, theta_on: theta_on, manifold: p_man}}
  inj3:      {file: ../src/powerbond/vehicles/parts/fuel/injector.yaml, parameters: {theta_B: 360}, signals: {crank: crank, theta_on: theta_on, manifold: p_man}}
  inj4:      {file: ../src/powerbond/vehicles/parts/fuel/injector.yaml, parameters: {theta_B: 540}, signals: {crank: crank, theta_on: theta_on, manifold: p_man}}
  regulator: {file: ../src/powerbond/vehicles/parts/fuel/regulator.yaml, parameters: {P_ref_0: MAP_0 - p_atm}, signals: {reference: p_man}}
  back:      {file: ../src/powerbond/vehicles/parts/fuel/pipe.yaml, parameters: {l: 4.0, D: 0.006}}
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
simulation: {t_end: 2, method: euler-si, dt: 1.0e-5, output_dt: 0.0002}
