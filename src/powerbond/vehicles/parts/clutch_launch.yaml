# Launch clutch in the converter slot (dual-clutch and automated or driver-operated manual
# gearboxes): a dry or wet friction clutch between the engine and the gearbox input, its capacity
# rising with the faster of its two sides' speeds as a driver or a clutch controller lets it in:
#   T_cap = max(T_max clamp((max(w_in, w_out) - w_engage) / (w_full - w_engage), 0, 1) (1 - interrupt x shifting),
#               T_creep x creep x clamp((w_in - w_creep) / dw_creep, 0, 1))
# a stick-slip friction (docs/conventions.md §6): locked it holds exactly zero slip while the torque
# is within the capacity. At idle with the car stopped (both sides below w_engage) it is open, so
# the engine idles; pulling away it slips until the speeds meet; moving, the gearbox side holds it
# in (after a shift it closes on the new gear even when the engine fell to idle meanwhile). A dual
# clutch's controller keeps it slipping at T_creep in drive while the engine runs and the brake is
# released (`creep` 1; a vehicle gives it running x (1 - brake / 0.05), clamped): the car creeps off
# as on a torque converter when the driver lets go of the brake, and stands with the clutch open
# while the brake is held. It lets go as the engine is pulled below w_creep (the controller's
# anti-stall: a creeping car that slows further does not drag its engine down with it).
# `interrupt: 1` opens it while the gearbox shifts (a manual's torque interruption); a dual clutch
# hands the torque over (interrupt 0).
# Signal inputs: shifting (0/1, from the gearbox), creep (0..1: the engine runs, the brake released).
name: clutch_launch
parameters:
  J_i: 0.08         # flywheel side (clutch housing, pressure plate) [kg m^2]
  J_t: 0.02         # gearbox input shaft and clutch disc [kg m^2]
  T_max: 400        # capacity fully engaged [N m] (1.5 to 2 times the engine's torque)
  w_engage: 90      # the clutch starts to take torque at this engine speed [rad/s] (860 rpm)
  w_full: 125       # fully engaged above this engine speed [rad/s] (1200 rpm)
  interrupt: 0      # 1: opens while the gearbox shifts (manual), 0: hands over (dual clutch)
  T_creep: 0        # the creep torque a dual clutch slips at in drive [N m] (0: open at a stop)
  w_creep: 60       # the creep lets go below this engine speed [rad/s]
  dw_creep: 8       # over this much more [rad/s]
signals:
  shifting: 0
  creep: 1
  engagement: clamp((max(impeller.f, turbine.f) - w_engage)/(w_full - w_engage), 0, 1)*(1 - interrupt*clamp(shifting, 0, 1))
elements:
  impeller:  {type: '1'}                       # engine side
  impeller_inertia: {type: I, inertia: J_i}
  turbine:   {type: '1'}                       # gearbox side
  turbine_inertia: {type: I, inertia: J_t}
  clutch_in:  {type: '0'}                      # the clutch's torque at the engine's speed
  clutch_out: {type: '0'}                      # the same torque at the gearbox's speed
  clutch_slip: {type: '1'}                     # engine minus gearbox speed
  clutch:    {type: R, friction: "max(T_max*engagement, T_creep*clamp(creep, 0, 1)*clamp((impeller.f - w_creep)/dw_creep, 0, 1))"}
bonds:
  - [impeller, impeller_inertia]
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
