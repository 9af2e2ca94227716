# The driving-simulator hatchback of seed 002 (issue 19, first part): its 1.8 L turbocharged engine
# (225 N m, 160 kW: engine_turbo.yaml, docs/turbocharger.md) with a manual gearbox, on
# sedan-manual's driveline, wheels, tyres and body with a hatchback's mass and aerodynamics
# (typical values, the seed gives none: 1400 kg with its driver, C_d 0.32, A_f 2.2 m², 225/45R17
# tyres), and seed 002's test driver: idling until 2 s, then the clutch in at full throttle and
# through the gears, upshifting at 6900 rpm (past the power peak at 6800). It states only what
# differs from its base. The chassis is longitudinal (heave and pitch): seed 002's turning,
# rolling chassis is not built yet.
base: sedan_manual.yaml
name: hatch_turbo
description: >
  Hatchback, 1.8 L turbocharged mean-value engine (compressor, intercooler, throttle, manifold,
  exhaust manifold, turbine with a wastegate held to a boost target), dry clutch, five-speed
  manual gearbox, final drive and half shafts, driven front wheels with brakes and slip tyres,
  body with road load, heave and pitch; an open-loop driver launches at t = 2 s with full throttle
  and shifts up at 6900 rpm.
signals:
  boost_pressure: engine.boost_pressure
  turbo_speed: engine.turbo_speed
submodels:
  engine:       {file: parts/engine_turbo.yaml}
  final_drive:  {parameters: {R_FD: 3.65}}
  wheel_left:   {parameters: {r_w: 0.316, T_b_max: 1600}}
  wheel_right:  {parameters: {r_w: 0.316, T_b_max: 1600}}
  body:         {parameters: {m: 1400, r_w: 0.316, C_d: 0.32, A_f: 2.2, s_nd: 0.40}}
  driver:       {parameters: {w_shift: 722.6}}
simulation: {t_end: 40, method: ros2, dt: 0.001, output_dt: 0.01}
