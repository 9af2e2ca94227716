# Automatic gearbox (seed 000 §3.2.3): a ratio that changes at events, chosen by a shift schedule
# of vehicle speed and throttle with hysteresis (upshift above up(gear, throttle), downshift below
# down(gear, throttle) < up(gear - 1, throttle)), at least t_hold after the previous shift.
# Ratios: a ZF 4HP16-like four-speed.
#   w_out = w_in / ratio,  T_out = ratio T_in (an MTF of ratio 1/ratio: e_in = e_out / ratio)
# Spin losses (oil pump, churning, clutch packs) as a drag torque on the input shaft:
#   T_drag = T_0 tanh(w_in / 1 rad/s) + c w_in      (about 0.5 kW at 2000 rpm)
# Signal inputs: vehicle_speed [m/s], throttle (0..1).
name: gearbox
parameters:
  r1: 2.719
  r2: 1.487
  r3: 1.000
  r4: 0.717
  J_out: 0.02       # output shaft and parking gear [kg m^2]
  v_lockup: 16      # lock-up above this speed in 3rd and 4th [m/s]
  t_hold: 1.0       # a shift waits this long after the last one [s] (no busy shifting)
  tau_pedal: 1.5    # the schedule's memory of the pedal [s]
  t_shift: 0.3      # the ratio moves from the old gear's to the new one's over this time [s]
  T_0: 1.5          # spin loss torque [N m]
  c_drag: 0.005     # its viscous part [N m s/rad]
# The schedule reads the shift pedal max(throttle, its 1.5 s memory): a pedal that dips does not
# upshift at once, a pedal pressed down kicks down at once. At full throttle the upshifts come near
# the power peak (about 5400 rpm in the sedan's gears).
tables:
  up:   {x: [1, 2, 3], y: [0, 0.5, 1.0], values: [[4.5, 7.0, 16.0], [9.0, 14.0, 29.0], [14.0, 21.0, 42.0]]}   # [m/s]
  down: {x: [2, 3, 4], y: [0, 0.5, 1.0], values: [[3.0, 4.5, 7.0], [6.5, 9.0, 22.0], [11.0, 15.0, 34.0]]}   # [m/s]
signals:
  vehicle_speed: 0
  throttle: 0
  pedal_memory: {der: (throttle - pedal_memory)/tau_pedal}
  shift_pedal: max(throttle, pedal_memory)
  ratio: ratio_from + (ratio_to - ratio_from)*clamp((t - last_shift)/t_shift, 0, 1)   # the inertia phase
  lockup: locking   # the converter's lock-up command (0/1), changed only at events
discrete:
  gear: 1
  gear_from: 1      # the gear a shift starts from (the clutches of a planetary set, gearbox_planetary.yaml)
  ratio_from: r1    # the ratio a shift starts from
  ratio_to: r1      # and goes to
  last_shift: -10   # time of the last shift [s]
  locking: 0        # 1 while the lock-up is applied: in 3rd and 4th above v_lockup below 0.6 pedal, out of a
                    # shift; released at a shift or when any of these fails. Events, not a signal: a command
                    # that jumped with the speed inside a step would switch the clutch's capacity between the
                    # stages of a step, and a lock found there would hold a slip (2.2 rad/s on US06).
events:
  upshift:            # fires when the speed is above up(gear, throttle) and t_hold has passed
    when: min(vehicle_speed - up(gear, shift_pedal), t - last_shift - t_hold) > 0
    if: gear < 4
    do: {locking: 0, gear_from: gear, gear: gear + 1, ratio_from: ratio, ratio_to: "r2 if gear == 1 else (r3 if gear == 2 else r4)", last_shift: t}
  downshift:
    when: min(down(gear, shift_pedal) - vehicle_speed, t - last_shift - t_hold) > 0
    if: gear > 1
    do: {locking: 0, gear_from: gear, gear: gear - 1, ratio_from: ratio, ratio_to: "r1 if gear == 2 else (r2 if gear == 3 else r3)", last_shift: t}
  lockup_apply:
    when: min(gear - 2.5, vehicle_speed - v_lockup, 0.6 - throttle, t - last_shift - t_shift) > 0
    if: locking < 0.5
    do: {locking: 1}
  lockup_release:
    when: max(2.5 - gear, v_lockup - vehicle_speed, throttle - 0.6) > 0
    if: locking > 0.5
    do: {locking: 0}
elements:
  input_shaft:  {type: '1'}
  gears:  {type: MTF, ratio: 1/ratio}
  output_shaft: {type: '1'}
  output_inertia: {type: I, inertia: J_out}
  drag: {type: R, effort: "T_0*tanh(f/1.0) + c_drag*f"}
bonds:
  - [input_shaft, drag]
  - [input_shaft, gears]
  - [gears, output_shaft]
  - [output_shaft, output_inertia]
ports:
  input:  {element: input_shaft, domain: rotational}
  output: {element: output_shaft, domain: rotational}
simulation: {t_end: 1}
