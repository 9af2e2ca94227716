# A 1-2 upshift under power in the four-speed planetary automatic (gearbox_planetary.yaml, seed 003
# §VII): a torque source with the engine's inertia drives the gear set; its output turns the car's
# inertia reflected to the gearbox output (J_v) through a shaft spring and damper, against a road
# load. The schedule (gearbox.yaml's, read at vehicle_speed) calls 2nd at t_shift: the band fills
# and ramps while the low/reverse clutch ramps off (torque phase), then the band slips the engine
# down to the 2nd gear's speed (inertia phase) and locks. docs/control-oriented.md §15.
name: planetary_upshift
parameters:
  T_e: 150          # engine torque [N m] (less 0.02 N m s/rad of its speed)
  J_e: 0.2          # engine inertia [kg m^2]
  w_start: 150      # engine speed at t = 0 [rad/s], in 1st
  J_v: 8.0          # the car at the gearbox output [kg m^2]
  k_out: 6000       # output shaft stiffness [N m/rad]
  c_out: 20         # its damping [N m s/rad]
  t_shift: 1.0      # the schedule's speed passes the 1-2 line [s]
submodels:
  gearbox:
    file: lib:gearbox_planetary
    signals: {vehicle_speed: "10 if t > t_shift else 0", throttle: 0.5}
elements:
  engine: {type: Se, effort: "T_e - 0.02*engine_shaft.f"}
  engine_shaft: {type: '1'}
  engine_inertia: {type: I, inertia: J_e, p0: J_e*w_start}
  twist_node: {type: '0'}
  twist: {type: '1'}
  shaft: {type: C, stiffness: k_out}
  shaft_damping: {type: R, resistance: c_out}
  vehicle: {type: '1'}
  vehicle_inertia: {type: I, inertia: J_v, p0: J_v*w_start/gearbox.r1}
  road_load: {type: R, effort: "10 + 0.004*f**2"}
bonds:
  - [engine, engine_shaft]
  - [engine_shaft, engine_inertia]
  - [engine_shaft, gearbox.input]
  - [gearbox.output, twist_node]
  - [twist_node, twist]
  - [twist, shaft]
  - [twist, shaft_damping]
  - [twist_node, vehicle]
  - [vehicle, vehicle_inertia]
  - [vehicle, road_load]
signals:
  output_torque: shaft.e        # [N m]
  engine_speed: engine_shaft.f  # [rad/s]
simulation: {t_end: 2.5, method: rk4, dt: 1.0e-4, output_dt: 1.0e-3}
