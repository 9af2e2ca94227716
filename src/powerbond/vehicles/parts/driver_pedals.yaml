# Open-loop driver: the throttle and brake pedals as time profiles (inputs, replaced at run time
# with `inputs=` or inline here), e.g. a tip-in or seed 000's variable-throttle profile.
name: driver_pedals
inputs:
  throttle_profile: {t: [0, 2, 2.5, 10], values: [0, 0, 0.5, 0.5]}
  brake_profile:    {t: [0, 10], values: [0, 0]}
signals:
  throttle: clamp(throttle_profile, 0, 1)
  brake: clamp(brake_profile, 0, 1)
elements: {}
bonds: []
simulation: {t_end: 10}
