# Dry single-plate friction clutch for a manual gearbox (fills the `converter` slot; seed 002's
# launch: "t=2 launch starts, i.e. clutch engagement starts"). The disc is splined onto the gearbox
# input shaft; its facings slip between the flywheel and the pressure plate. A stick–slip friction
# (docs/conventions.md §6), written like the torque converter's lock-up clutch:
#   capacity  T_c = T_c_max clamp(clutch, 0, 1),  T_c_max = 2 mu F_clamp r_m   (two faces, uniform wear)
#   slipping  T = +-T_c,   stuck  w_engine = w_f exactly (any |T| <= T_c)
#   facings   J_f dw_f/dt = T - T_d,   T_d = k_d theta + c_d (w_f - w_c)   (the torsional damper's
#             springs between the facings' plate and the hub, theta their twist)
#   hub       J_c dw_c/dt = T_d - T_gearbox   (hub, gearbox input shaft and the gears turning with it)
# Signal input: clutch (0 pedal down, open .. 1 pedal up, engaged).
name: clutch
parameters:
  mu: 0.30          # facing friction coefficient (organic facings, 0.25-0.35)
  F_clamp: 5000     # diaphragm-spring clamp load, pedal up [N]
  r_o: 0.1125       # facing outer radius (225 mm disc, the size of 2.0 L compact cars) [m]
  r_i: 0.075        # facing inner radius [m]
  T_c_max: 2*mu*F_clamp*(r_o + r_i)/2   # 281.25 N m: 1.64 x the engine's 171 N m
  J_f: 0.004        # facings, cushion segments and the disc's outer plates [kg m^2]
  J_c: 0.011        # hub, gearbox input shaft and the gears turning with it [kg m^2] (0.015 with J_f)
  k_d: 1000         # torsional damper springs [N m/rad] (17.5 N m/deg: ~10 deg at the engine's 171 N m)
  c_d: 1.0          # their damping [N m s/rad] (the damper's friction washers, as a viscous term)
signals:
  clutch: 0
  capacity: T_c_max*clamp(clutch, 0, 1)   # [N m]
  slip: clutch_slip.f                     # engine minus facings' speed [rad/s]
  torque: plates.e                        # the torque the clutch transmits [N m]
elements:
  clutch_in:   {type: '0'}                 # the clutch's torque at the engine's speed (the port)
  clutch_out:  {type: '0'}                 # the same torque at the facings' speed
  clutch_slip: {type: '1'}                 # engine minus facings' speed
  plates:      {type: R, friction: capacity}   # the facings between flywheel and pressure plate
  facings:     {type: '1'}                 # the facings' speed
  facings_inertia: {type: I, inertia: J_f}
  damper_in:   {type: '0'}                 # the damper's torque at the facings' speed
  damper_twist: {type: '1'}                # facings minus hub speed
  damper_springs: {type: C, stiffness: k_d}
  damper_friction: {type: R, resistance: c_d}
  damper_out:  {type: '0'}                 # the damper's torque at the hub's speed
  disc:        {type: '1'}                 # hub and gearbox input shaft speed
  disc_inertia: {type: I, inertia: J_c}
bonds:
  - [clutch_in, clutch_slip]
  - [clutch_slip, plates]
  - [clutch_in, clutch_out]
  - [clutch_out, facings]
  - [facings, facings_inertia]
  - [facings, damper_in]
  - [damper_in, damper_twist]
  - [damper_twist, damper_springs]
  - [damper_twist, damper_friction]
  - [damper_in, damper_out]
  - [damper_out, disc]
  - [disc, disc_inertia]
ports:
  input:  {element: clutch_in, domain: rotational}   # alone: held still (a 0-junction port)
  output: {element: disc, domain: rotational}
simulation: {t_end: 1}
