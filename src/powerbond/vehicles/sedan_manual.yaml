# The built-in compact sedan with a five-speed manual gearbox: a 2004 Chevrolet Optra 2.0 manual-like
# car, the sedan's engine, final drive, wheels, tyres and body (sedan.yaml) with a dry clutch in the
# converter slot, a synchromesh five-speed and an open-loop launch-and-shift driver (seed 002's
# acceleration test; docs/manual-gearbox.md). Signals in SI: speeds [m/s, rad/s], torques [N m].
name: sedan_manual
description: >
  Compact sedan, 2.0 L mean-value engine, dry single-plate clutch, five-speed manual gearbox whose
  gear follows the lever at an event, final drive and half shafts, driven front wheels with brakes
  and slip tyres, body with road load; an open-loop driver launches at t = 2 s with full throttle
  and shifts up at 5800 rpm.
parameters: {}
tables:             # the road: grade (rise/run) over distance [m]; replaced by `--road FILE.csv`
  road_grade: {x: [0, 1000000], values: [0, 0]}
signals:            # what the vehicle command reports
  vehicle_speed: body.chassis.f
  engine_speed: engine.w
  gear: gearbox.gear
  fuel_rate: engine.fuel_rate
  fuel_used: engine.fuel_used
  distance: body.distance
  manifold_pressure: engine.manifold_pressure
  throttle: driver.throttle
  brake: driver.brake
  clutch: driver.clutch
  clutch_slip: converter.clutch_slip.f
elements:
  front_axle: {type: '1'}     # the two tyres' forces add at the body's speed
submodels:
  engine:       {file: parts/engine.yaml, signals: {throttle: driver.throttle}}
  converter:    {file: parts/clutch.yaml, signals: {clutch: driver.clutch}}
  gearbox:      {file: parts/gearbox_manual.yaml, signals: {gear_command: driver.gear_command}}
  final_drive:  {file: parts/final_drive.yaml}
  wheel_left:   {file: parts/wheel.yaml, signals: {brake: driver.brake}}
  wheel_right:  {file: parts/wheel.yaml, signals: {brake: driver.brake}}
  tyre_left:    {file: parts/tyre_magic.yaml, signals: {vehicle_speed: vehicle_speed, normal_load: body.front_load/2}}
  tyre_right:   {file: parts/tyre_magic.yaml, signals: {vehicle_speed: vehicle_speed, normal_load: body.front_load/2}}
  body:         {file: parts/body_pitch.yaml, signals: {grade: road_grade(body.distance)}}
  driver:
    file: parts/driver_manual.yaml
    signals: {engine_speed: engine_speed}
bonds:
  - [engine.shaft, converter.input]
  - [converter.output, gearbox.input]
  - [gearbox.output, final_drive.input]
  - [final_drive.left, wheel_left.axle]
  - [final_drive.right, wheel_right.axle]
  - [wheel_left.contact, tyre_left.rim]
  - [wheel_right.contact, tyre_right.rim]
  - [tyre_left.road, front_axle]
  - [tyre_right.road, front_axle]
  - [front_axle, body.drive]
simulation: {t_end: 40, method: rk4, dt: 0.001, output_dt: 0.01}
