# Torque converter (seed 000 §3.2.3, seed 003 §torque converter): static capacity-factor and
# torque-ratio curves of the speed ratio SR = w_t / w_i.
#   impeller torque  T_i = c(SR) w_i |w_i|   (c = 1/K^2, K the capacity factor [rad/s/sqrt(N m)])
#   turbine torque   T_t = TR(SR) T_i
# Beyond SR = 1 (the turbine overruns: coasting) c turns negative: the converter brakes the car
# with the engine. Its loss is T_i w_i - T_t w_t >= 0 (the two modulated sources' net power).
# The lock-up clutch between impeller and turbine is a stick–slip friction of capacity
# T_lu x lockup (docs/conventions.md §6): engaged it holds zero slip. Signal input: lockup (0..1).
name: torque_converter
parameters:
  J_i: 0.05         # impeller (and converter housing) inertia [kg m^2]
  J_t: 0.04         # turbine and gearbox input inertia [kg m^2]
  w_eps: 1.0        # smallest impeller speed used in SR [rad/s]
  T_lu: 300         # lock-up clutch capacity, fully applied [N m]
tables:
  capacity: {x: [0, 0.5, 0.8, 0.9, 0.95, 1.0, 1.05, 1.2, 2.0],                       # c(SR) [N m s^2]
             values: [4.0e-3, 3.8e-3, 3.0e-3, 2.0e-3, 1.1e-3, 0, -1.1e-3, -3.0e-3, -4.0e-3]}
  torque_ratio: {x: [0, 0.5, 0.8, 0.85, 2.0], values: [2.0, 1.55, 1.1, 1.0, 1.0]}    # TR(SR)
signals:
  lockup: 0
  speed_ratio: turbine.f/max(impeller.f, w_eps)
  pump_torque: capacity(speed_ratio)*impeller.f*abs(impeller.f)       # [N m]
elements:
  impeller:  {type: '1'}
  impeller_inertia: {type: I, inertia: J_i}
  pump:      {type: MSe, effort: pump_torque}                             # the load on the engine
  turbine:   {type: '1'}
  turbine_inertia: {type: I, inertia: J_t}
  stator:    {type: MSe, effort: torque_ratio(speed_ratio)*pump_torque}   # the torque on the turbine
  clutch_in:  {type: '0'}                      # the clutch's torque at the impeller's speed
  clutch_out: {type: '0'}                      # the same torque at the turbine's speed
  clutch_slip: {type: '1'}                     # impeller minus turbine speed
  clutch:    {type: R, friction: "T_lu*clamp(lockup, 0, 1)"}
bonds:
  - [impeller, impeller_inertia]
  - [impeller, pump]
  - [stator, turbine]
  - [turbine, turbine_inertia]
  - [impeller, clutch_in]
  - [clutch_in, clutch_slip]
  - [clutch_slip, clutch]
  - [clutch_in, clutch_out]
  - [clutch_out, turbine]
ports:
  input:  {element: impeller, domain: rotational}
  output: {element: turbine, domain: rotational}
simulation: {t_end: 1}
