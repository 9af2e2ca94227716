# The driven wheels with their brakes and tyres (seed 000 §3.2.3, §4.3; seed 004's tyre), lumped
# as one axle. The brake is a stick-slip friction of capacity T_b,max x brake (docs/conventions.md §6),
# so a stopped car stays stopped. The tyre's longitudinal force uses the relaxation-length form of
# the slip, well behaved at standstill:
#   F = k_x x (saturating at mu F_z),  dx/dt = (w r - v) - |v| F / C_kappa
# i.e. the tread spring k_x = C_kappa / sigma in series with a sliding damper of rate |v| / C_kappa:
# at v = 0 the tyre is a spring, at speed F -> C_kappa (w r - v)/|v| = C_kappa x slip.
# Signal inputs: brake (0..1), vehicle_speed [m/s].
name: wheels
parameters:
  r_w: 0.305        # rolling radius [m] (195/55 R15)
  J_w: 1.8          # two wheels, tyres, brake discs, hubs [kg m^2]
  T_b_max: 2500     # brake torque of this axle at full pedal [N m]
  C_kappa: 1.2e5    # slip stiffness of the two tyres [N per unit slip]
  sigma: 0.3        # relaxation length [m]
  mu: 1.0           # peak friction coefficient
  F_z: 7400         # load on the driven axle [N]
signals:
  brake: 0
  vehicle_speed: 0
elements:
  hub:      {type: '1'}                                   # wheel speed w [rad/s]
  inertia:  {type: I, inertia: J_w}
  brakes:   {type: R, friction: "T_b_max*clamp(brake, 0, 1)"}
  rolling:  {type: TF, ratio: r_w}                        # T = r F, v_rim = r w
  rim:      {type: '0'}                                   # tyre force; rim speed w r
  road_side: {type: '0'}                                  # tyre force; vehicle speed
  slip:     {type: '1'}                                   # w r - v
  tread:    {type: '0'}
  deflection: {type: C, effort: "mu*F_z*tanh(C_kappa/sigma*q/(mu*F_z))"}
  sliding:  {type: R, flow: "abs(vehicle_speed)*e/C_kappa"}
bonds:
  - [hub, inertia]
  - [hub, brakes]
  - [hub, rolling]
  - [rolling, rim]
  - [rim, slip]
  - [rim, road_side]
  - [slip, tread]
  - [tread, deflection]
  - [tread, sliding]
ports:
  axle: {element: hub, domain: rotational}
  road: {element: road_side, domain: translational}
simulation: {t_end: 1}
