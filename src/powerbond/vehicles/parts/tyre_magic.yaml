# Tyre, longitudinal, with Pacejka's magic formula and first-order slip relaxation (seed 004's
# tyre; no contact filtering: its road is flat), and rolling resistance.
#   kappa' = x / sigma,   sigma dkappa'/dt = (v_rim - v) - |v| kappa'      (well behaved at v = 0)
#   F_x = F_z D sin(C atan(B kappa' - E (B kappa' - atan(B kappa'))))
#   F_rr = C_rr F_z tanh(v / v_rr)
# The tread deflection x is a C (e = F_x(x)); the sliding |v| x / sigma is an R in parallel; the
# slip velocity v_rim - v drives both. F_z is the signal normal_load (default: the parameter F_z;
# the vehicles give it their body's front_load / 2, which follows pitch and acceleration with
# body_pitch.yaml). Signal inputs: vehicle_speed [m/s], normal_load [N].
name: tyre_magic
parameters:
  F_z: 3700         # normal load [N] when the signal normal_load is not given
  B: 10.0           # stiffness factor (dry asphalt)
  C: 1.9            # shape factor
  D: 1.0            # peak friction coefficient
  E: 0.97           # curvature factor
  sigma: 0.3        # relaxation length [m]
  C_rr: 0.010       # rolling resistance coefficient
  v_rr: 0.1         # speed over which rolling resistance builds up [m/s]
signals:
  vehicle_speed: 0
  normal_load: F_z                          # normal load [N]; a vehicle gives its body's front_load/2
  slip: deflection.q/sigma                  # the relaxed slip kappa'
elements:
  rim_side:   {type: '0'}                   # tyre force, rim speed
  road_side:  {type: '0'}                   # tyre force, vehicle speed
  slipping:   {type: '1'}                   # v_rim - v
  tread:      {type: '0'}
  deflection: {type: C, effort: "normal_load*D*sin(C*atan(B*q/sigma - E*(B*q/sigma - atan(B*q/sigma))))"}
  sliding:    {type: R, flow: "abs(vehicle_speed)*deflection.q/sigma"}
  rolling:    {type: '1'}                   # vehicle speed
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
