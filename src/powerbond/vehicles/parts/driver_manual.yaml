# Open-loop launch-and-shift driver for a manual gearbox (seed 002's test: "t=0 vehicle standing at
# rest with engine idling; t=2 launch starts, i.e. clutch engagement starts; the vehicle
# accelerates at full throttle through the gears"). Until t_launch: 1st gear, clutch open, throttle
# closed (the engine idles on its idle-speed controller). From t_launch: full throttle (or
# throttle_profile) and the clutch engaged over t_engage. When the engine passes w_shift (and
# gear < n_gears), a shift, at tau = t - shift_start:
#   0 .. t_lift                  throttle off (linear)
#   t_lift .. t_lift + t_open    clutch out (linear), the engine already pulling no more
#   t_select                     the lever moves: gear_command + 1 (the gearbox engages it)
#   t_shift .. t_shift + t_close clutch back in and throttle back on (linear)
# Signal inputs: engine_speed [rad/s], throttle_profile (0..1, default 1 from t_launch).
# Outputs: throttle, brake (0), clutch (0 open .. 1 engaged), gear_command (1 .. n_gears).
name: driver_manual
parameters:
  t_launch: 2.0     # the launch starts [s]
  t_engage: 1.0     # clutch take-up at the launch [s]
  w_shift: 607.4    # upshift at 5800 rpm [rad/s], past the 5400 rpm power peak: the next gear starts at 3350-4560 rpm
  n_gears: 5
  t_lift: 0.05      # throttle off [s]
  t_open: 0.1       # clutch out, after the throttle [s]
  t_select: 0.15    # the lever reaches the next gear's synchroniser [s]
  t_shift: 0.4      # the clutch starts back in (the synchroniser has done its work) [s]
  t_close: 0.3      # clutch back in, throttle back on [s]
signals:
  engine_speed: 0
  throttle_profile: "1 if t >= t_launch else 0"
  since: t - shift_start                                   # time into the last shift [s]
  back_in: clamp((since - t_shift)/t_close, 0, 1)                   # 0 .. 1 as the shift ends
  foot_up: clamp(1 - clamp(since/t_lift, 0, 1) + back_in, 0, 1)                # throttle foot: 1 off shift
  pedal_up: clamp(1 - clamp((since - t_lift)/t_open, 0, 1) + back_in, 0, 1)    # clutch pedal: 1 off shift
  throttle: clamp(throttle_profile, 0, 1)*foot_up
  brake: 0
  clutch: min(clamp((t - t_launch)/t_engage, 0, 1), pedal_up)
  gear_command: "gear_selected - 1 if since < t_select else gear_selected"
discrete:
  gear_selected: 1          # the gear of the shift under way (or the last one)
  shift_start: -100         # when it began [s]
events:
  shift:            # the engine passes w_shift, the clutch fully in since the launch or the last shift
    when: min(engine_speed - w_shift, t - t_launch - t_engage, since - t_shift - t_close)
    if: gear_selected < n_gears
    do: {gear_selected: gear_selected + 1, shift_start: t}
elements: {}
bonds: []
simulation: {t_end: 10}
