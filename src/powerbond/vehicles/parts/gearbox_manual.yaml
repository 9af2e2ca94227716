# Five-speed manual gearbox (synchromesh), Chevrolet Optra / Daewoo Lacetti 2.0 manual-like ratios.
# Signal input: gear_command (the lever, 1 .. 5). In a gear,
#   w_gear = w_in / ratio,  T_out = ratio T_in   (an MTF of ratio 1/ratio: e_in = e_out / ratio)
# and the engaged gear's dog teeth lock its wheel to the output shaft: a stick–slip friction of
# capacity T_dog (docs/conventions.md §6) on the slip w_gear - w_out, exactly zero while engaged.
# A shift, at events (docs/manual-gearbox.md): the lever leaves the gear (select: the dog teeth
# come out, their capacity falling to zero over t_dog), the new gear's synchroniser cone takes hold
# (neutral: gear and ratio change; the cone's torque T_sync opposes the slip), the speeds meet
# (engage: the cone has carried the slip through zero, the dog teeth go in and lock it). The
# cone's heat, ½ J_red s0², is the energy the shift costs; momentum is kept. At rest the new gear
# goes straight in. Spin losses on the input shaft (bearings, seals, churning; "gearbox
# friction" in the ledger):   T_drag = T_drag tanh(w_in / 1 rad/s) + c_drag w_in.
# The input shaft turns with the clutch disc (its inertia is the clutch's J_c): alone, the input
# port holds it still.
name: gearbox_manual
parameters:
  r1: 3.545
  r2: 2.048
  r3: 1.346
  r4: 0.971
  r5: 0.763
  J_out: 0.02       # output shaft, synchroniser hubs and sleeves, final drive pinion [kg m^2]
  T_drag: 1.5       # speed-independent spin loss at the input [N m]
  c_drag: 0.005     # viscous spin loss [N m s/rad] (1.5 + 3 N m at 600 rad/s: 2.7 kW, 3 % of 89 kW)
  T_sync: 60        # synchroniser cone torque at the output shaft [N m] (1-2 shift: ~0.13 s)
  T_dog: 5000       # dog teeth: more than the clutch can pass in 1st (281 x 3.545 = 997 N m) [N m]
  t_dog: 0.01       # the dog teeth come out over this time [s]
  w_margin: 0.01    # the teeth go in when the cone has just carried the slip past zero by this [rad/s]
signals:
  gear_command: 1
  selected: clamp(floor(gear_command + 0.5), 1, 5)     # the nearest gear the box has
  target_ratio: "r1 if target == 1 else (r2 if target == 2 else (r3 if target == 3 else (r4 if target == 4 else r5)))"
  selected_ratio: "r1 if selected == 1 else (r2 if selected == 2 else (r3 if selected == 3 else (r4 if selected == 4 else r5)))"
  dog_capacity: "T_dog if dog_in > 0.5 else T_dog*clamp(1 - (t - dog_time)/t_dog, 0, 1)"   # [N m]
  slip: dog_slip.f                                       # the gear's speed minus the output shaft's [rad/s]
  at_rest: "1 if shaft.f == 0 and output_shaft.f == 0 else 0"
discrete:
  gear: 1           # the gear engaged or being synchronised
  ratio: r1
  target: 1         # the gear the lever is in
  dog_in: 1         # the dog teeth are in (1) or out (0)
  dog_time: -1      # when they last moved [s]
  synchronising: 0  # the cone is slipping
  sync_sign: 1      # the sign of the slip it removes
events:
  select:           # the lever has left the gear: its dog teeth come out. At rest the new gear goes
    when: "abs(gear_command - target) - 0.5 if t > 0 else -1"   # straight in (so a lever not in 1st
                                              # at t = 0 is taken at once); while a cone is at work the new one takes over
    do: {target: selected,
         dog_in: "dog_in if at_rest > 0.5 else 0",
         dog_time: "t if at_rest < 0.5 and dog_in > 0.5 else dog_time",
         gear: "selected if at_rest > 0.5 or synchronising > 0.5 else gear",
         ratio: "selected_ratio if at_rest > 0.5 or synchronising > 0.5 else ratio",
         sync_sign: "(1 if shaft.f/selected_ratio > output_shaft.f else -1) if synchronising > 0.5 else sync_sign"}
  neutral:          # the old gear's teeth are out: the new gear's cone takes hold
    when: t - dog_time - t_dog
    if: dog_in < 0.5 and synchronising < 0.5
    do: {gear: target, ratio: target_ratio, synchronising: 1,
         sync_sign: "1 if shaft.f/target_ratio > output_shaft.f else -1"}
  engage:           # the speeds have met: the dog teeth go in (just past zero: the dog's slip is not
    when: -sync_sign*slip - w_margin    #  exactly zero when its capacity starts to rise)
    if: synchronising > 0.5
    do: {synchronising: 0, dog_in: 1, dog_time: t}
elements:
  input_shaft:  {type: '0'}                 # the port: the disc's speed comes in (alone: held still)
  shaft:        {type: '1'}                 # input shaft speed
  drag:         {type: R, effort: "T_drag*tanh(f/1) + c_drag*f"}
  gears:        {type: MTF, ratio: 1/ratio}
  gear_wheel:   {type: '0'}                 # the dog's torque at the gear wheel's speed
  dog_slip:     {type: '1'}                 # gear wheel minus output shaft speed
  dog:          {type: R, friction: dog_capacity}
  synchro:      {type: R, effort: "sync_sign*T_sync*synchronising"}
  hub:          {type: '0'}                 # the same torque at the output shaft's speed
  output_shaft: {type: '1'}
  output_inertia: {type: I, inertia: J_out}
bonds:
  - [input_shaft, shaft]
  - [shaft, drag]
  - [shaft, gears]
  - [gears, gear_wheel]
  - [gear_wheel, dog_slip]
  - [dog_slip, dog]
  - [dog_slip, synchro]
  - [gear_wheel, hub]
  - [hub, output_shaft]
  - [output_shaft, output_inertia]
ports:
  input:  {element: input_shaft, domain: rotational}
  output: {element: output_shaft, domain: rotational}
simulation: {t_end: 1}
