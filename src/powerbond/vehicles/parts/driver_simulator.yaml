# The driver of a driving simulator: the pedals and the lever as the host sets them (seed 002).
# Signal inputs (bound by vehicles/simulator.py to the vehicle's inputs, held over a host step):
# throttle_pedal and brake_pedal (0 .. 1), clutch_pedal (0 open .. 1 engaged; manual cars) and
# gear_request (the lever, 1 .. N; manual cars: held at its whole number, floor(g + 1e-9)).
# Out: throttle, brake, clutch, gear_command, as the closed-loop and pedal drivers give them.
name: driver_simulator
signals:
  throttle_pedal: 0
  brake_pedal: 0
  clutch_pedal: 1
  gear_request: 1
  throttle: clamp(throttle_pedal, 0, 1)
  brake: clamp(brake_pedal, 0, 1)
  clutch: clamp(clutch_pedal, 0, 1)
  gear_command: floor(gear_request + 1e-9)
elements: {}
bonds: []
simulation: {t_end: 10}
