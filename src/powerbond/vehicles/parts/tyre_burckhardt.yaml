# Tyre, longitudinal, with the Burckhardt friction curve (seed 004) and first-order slip relaxation,
# and rolling resistance.
#   kappa' = x / sigma,   sigma dkappa'/dt = (v_rim - v) - |v| kappa'      (well behaved at v = 0)
#   F_x = F_z sign(kappa') (c_1 (1 - exp(-c_2 |kappa'|)) - c_3 |kappa'|)
#   F_rr = C_rr F_z tanh(v / v_rr)
# Burckhardt's dry asphalt: c_1 = 1.2801, c_2 = 23.99, c_3 = 0.52. F_z is the signal normal_load
# (default: the parameter F_z; the vehicles give it their body's front_load / 2).
# Signal inputs: vehicle_speed [m/s], normal_load [N].
name: tyre_burckhardt
parameters:
  F_z: 3700         # normal load [N] when the signal normal_load is not given
  c_1: 1.2801
  c_2: 23.99
  c_3: 0.52
  sigma: 0.3        # relaxation length [m]
  C_rr: 0.010
  v_rr: 0.1
signals:
  vehicle_speed: 0
  normal_load: F_z                          # normal load [N]; a vehicle gives its body's front_load/2
  slip: deflection.q/sigma
elements:
  rim_side:   {type: '0'}
  road_side:  {type: '0'}
  slipping:   {type: '1'}
  tread:      {type: '0'}
  deflection: {type: C, effort: "normal_load*sign(q)*(c_1*(1 - exp(-c_2*abs(q)/sigma)) - c_3*abs(q)/sigma)"}
  sliding:    {type: R, flow: "abs(vehicle_speed)*deflection.q/sigma"}
  rolling:    {type: '1'}
  rolling_resistance: {type: R, effort: "C_rr*normal_load*tanh(f/v_rr)"}
bonds:
  - [rim_side, slipping]
  - [rim_side, road_side]
  - [slipping, tread]
  - [tread, deflection]
  - [tread, sliding]
  - [road_side, rolling]
  - [rolling, rolling_resistance]
ports:
  rim:  {element: rim_side, domain: translational}
  road: {element: rolling, domain: translational}
simulation: {t_end: 1}
