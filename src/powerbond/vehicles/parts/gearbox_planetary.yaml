# Four-speed planetary automatic (seed 003 §VII, Figs. 12-13, eqs. (7)-(12), Deur et al.): two simple
# planetary sets, five wet clutches and bands that are stick-slip frictions (docs/conventions.md §6,
# the seed's Karnopp model), the engine block pitching on its mounts, lumped transmission friction and
# clutch drag. The shift schedule is gearbox.yaml's (this file's base), so it fills the sedan's gearbox
# slot (`--part gearbox=gearbox_planetary`); its ratio ramp stays the driver's feed-forward.
# Kinematics (Willis, eq. (11)): set 1 has sun s1, ring r1 and its carrier on the output s; set 2 has
# sun s2, its carrier on r1 (the member r1c2) and its ring on the output,
#   w_s1 + h w_r1c2 = (1 + h) w_s,   w_s2 + g w_s = (1 + g) w_r1c2
#   => w_s2 = -(1 + g)/h w_s1 + (1 + g + h)/h w_s,  w_r1c2 = -w_s1/h + (1 + h)/h w_s          (11)
# as 0-junctions with TFs (the lever: sun, ring and carrier torques 1 : h : -(1 + h)). The input, sun 1
# and the output carry inertia; the two redundant members (the seed's w_s2, w_r1c2) are massless here,
# their speeds set by the sets (with inertias of their own they are dependent, eq. (7)'s full A, and
# the derivation of the five clutches' holds through them takes a minute: left out, their drums'
# inertia belongs to J_in and J_out).
# Clutches, slips (12) and gears (turbine t, engine block eb):
#   forward  F: t - s1     low/reverse L: r1c2 - eb     band B: s2 - eb     direct D: t - r1c2
#   reverse  R: t - s2
#   1st F+L: 1 + h   2nd F+B: (1 + g + h)/(1 + g)   3rd F+D: 1   4th D+B: g/(1 + g)   reverse R+L: -g
# h = 1.889 and g = 2.311 give Ford's CD4E front-drive four-speed (2.889, 1.571, 1.000, 0.698,
# R 2.311 against its published 2.310); the seed gives no numbers: every value below is chosen.
# Clutch torque (static capacity T_max at line pressure, a Stribeck rise at low slip (the seed's
# "abrupt torque growth at the end of the engagement"), a drag at any pressure):
#   T = T_max p/p_line (1 + k_str exp(-(w/w_str)^2))/(1 + k_str) (stuck: the hold)
#   T_drag = T_open tanh(w / w_open)   (the open pack's oil shear, saturating at high slip)
# Pressures (signals, each replaceable by a profile): line pressure while the clutch is applied in
# the gear and the gear it came from; an on-coming clutch fills for t_fill and ramps up over t_apply,
# an off-going one ramps down over t_release from t_fill after the shift (a clutch-to-clutch shift:
# torque phase while both carry torque, inertia phase while the on-coming one slips).
# Engine block (eq. (9), (10)): J_eb dw_eb/dt = T_L + T_B + block_torque - b_eb w_eb - k_eb int w_eb dt;
# block_torque a signal input (the engine's reaction, -T_e, where the engine is modelled; default 0).
# Transmission friction: gearbox.yaml's spin loss on the input (R_ft) and on the output shaft (R_fs)
#   T_fs = T_fs0 tanh(w_s / 1 rad/s) + c_fs w_s
# The backlash 2 alpha_b and the half shafts (k_a, b_a) are final_drive_backlash.yaml.
# Signals out: gear, ratio (scheduled), lockup, pressure_F ... pressure_R [Pa], input_speed, output_speed.
name: gearbox_planetary
base: gearbox.yaml
parameters:
  h: 1.889          # ring/sun teeth of set 1 (chosen: CD4E-like)
  g: 2.311          # ring/sun teeth of set 2
  r1: 1 + h
  r2: (1 + g + h)/(1 + g)
  r3: 1
  r4: g/(1 + g)
  J_in: 0.04        # turbine shaft, the F, D, R drums and a share of sun 2's [kg m^2]
  J_s1: 0.006       # sun 1 and the forward hub [kg m^2]
  J_out: 0.05       # carrier 1, ring 2, the transfer gear and a share of carrier 2's [kg m^2]
  J_eb: 10          # engine block and transmission case in pitch [kg m^2]
  k_eb: 1.0e5       # mounts' pitch stiffness [N m/rad] (16 Hz with J_eb)
  b_eb: 300         # their damping [N m s/rad] (damping ratio 0.15)
  T_F: 600          # static capacity at line pressure, forward clutch [N m] (it carries 1.0 turbine torque in 1st)
  T_L: 2000         # low/reverse clutch (1.9 in 1st, 3.3 in reverse)
  T_B: 400          # 2-4 band (0.57 in 2nd, 0.30 in 4th)
  T_D: 600          # direct clutch (0.65 in 3rd, 1.0 in 4th)
  T_R: 600          # reverse clutch (1.0 in reverse)
  k_str: 0.2        # static over dynamic friction - 1 (Stribeck)
  w_str: 2          # slip of the Stribeck drop [rad/s]
  T_open: 1.0       # an open clutch's drag at high slip [N m]
  w_open: 20        # the slip at which it saturates [rad/s]
  p_line: 1.0e6     # line pressure [Pa]
  t_fill: 0.05      # an on-coming clutch's fill time [s]
  t_apply: 0.25     # its ramp to line pressure [s]
  t_release: 0.15   # an off-going clutch's ramp to zero [s]
  T_fs0: 0.5        # output shaft friction [N m]
  c_fs: 0.002       # its viscous part [N m s/rad]
signals:
  block_torque: 0
  on_ramp: clamp((t - last_shift - t_fill)/t_apply, 0, 1)
  off_ramp: clamp(1 - (t - last_shift - t_fill)/t_release, 0, 1)
  pressure_F: "p_line*((1 if gear_from <= 3.5 else on_ramp) if gear <= 3.5 else (off_ramp if gear_from <= 3.5 else 0))"
  pressure_L: "p_line*((1 if gear_from < 1.5 else on_ramp) if gear < 1.5 else (off_ramp if gear_from < 1.5 else 0))"
  pressure_B: "p_line*((1 if abs(gear_from - 3) > 0.5 and gear_from > 1.5 else on_ramp) if abs(gear - 3) > 0.5 and gear > 1.5 else (off_ramp if abs(gear_from - 3) > 0.5 and gear_from > 1.5 else 0))"
  pressure_D: "p_line*((1 if gear_from >= 2.5 else on_ramp) if gear >= 2.5 else (off_ramp if gear_from >= 2.5 else 0))"
  pressure_R: 0
  input_speed: input_shaft.f
  output_speed: output_shaft.f
elements:
  gears: null
  input_inertia: {type: I, inertia: J_in}
  sun1: {type: '1'}
  sun1_inertia: {type: I, inertia: J_s1}
  sun2: {type: '1'}
  ring1_carrier2: {type: '1'}
  output_drag: {type: R, effort: "T_fs0*tanh(f/1.0) + c_fs*f"}
  set1: {type: '0'}                            # w_s1 + h w_r1c2 - (1 + h) w_s = 0; its effort: the sun's torque
  set1_ring: {type: TF, ratio: h}
  set1_carrier: {type: TF, ratio: 1/(1 + h)}
  set2: {type: '0'}                            # w_s2 + g w_s - (1 + g) w_r1c2 = 0
  set2_ring: {type: TF, ratio: g}
  set2_carrier: {type: TF, ratio: 1/(1 + g)}
  block: {type: '1'}                           # engine block pitch speed w_eb
  block_inertia: {type: I, inertia: J_eb}
  mount: {type: C, stiffness: k_eb}
  mount_damping: {type: R, resistance: b_eb}
  block_load: {type: Se, effort: block_torque}
  forward_node: {type: '0'}
  forward_slip: {type: '1'}
  forward: {type: R, friction: "T_F*max(pressure_F, 0)/p_line*(1 + k_str*exp(-(forward_slip.f/w_str)**2))/(1 + k_str)"}
  forward_drag: {type: R, effort: "T_open*tanh(f/w_open)"}
  low_reverse_node: {type: '0'}
  low_reverse_slip: {type: '1'}
  low_reverse: {type: R, friction: "T_L*max(pressure_L, 0)/p_line*(1 + k_str*exp(-(low_reverse_slip.f/w_str)**2))/(1 + k_str)"}
  low_reverse_drag: {type: R, effort: "T_open*tanh(f/w_open)"}
  band_node: {type: '0'}
  band_slip: {type: '1'}
  band: {type: R, friction: "T_B*max(pressure_B, 0)/p_line*(1 + k_str*exp(-(band_slip.f/w_str)**2))/(1 + k_str)"}
  band_drag: {type: R, effort: "T_open*tanh(f/w_open)"}
  direct_node: {type: '0'}
  direct_slip: {type: '1'}
  direct: {type: R, friction: "T_D*max(pressure_D, 0)/p_line*(1 + k_str*exp(-(direct_slip.f/w_str)**2))/(1 + k_str)"}
  direct_drag: {type: R, effort: "T_open*tanh(f/w_open)"}
  reverse_node: {type: '0'}
  reverse_slip: {type: '1'}
  reverse: {type: R, friction: "T_R*max(pressure_R, 0)/p_line*(1 + k_str*exp(-(reverse_slip.f/w_str)**2))/(1 + k_str)"}
  reverse_drag: {type: R, effort: "T_open*tanh(f/w_open)"}
bonds:
  - [input_shaft, drag]
  - [input_shaft, input_inertia]
  - [sun1, sun1_inertia]
  - [output_shaft, output_inertia]
  - [output_shaft, output_drag]
  - [sun1, set1]                   # set 1
  - [ring1_carrier2, set1_ring]
  - [set1_ring, set1]
  - [set1, set1_carrier]
  - [set1_carrier, output_shaft]
  - [sun2, set2]                   # set 2
  - [output_shaft, set2_ring]
  - [set2_ring, set2]
  - [set2, set2_carrier]
  - [set2_carrier, ring1_carrier2]
  - [block, block_inertia]         # engine block on its mounts
  - [block, mount]
  - [block, mount_damping]
  - [block_load, block]
  - [input_shaft, forward_node]    # forward clutch: turbine - sun 1
  - [forward_node, forward_slip]
  - [forward_slip, forward]
  - [forward_slip, forward_drag]
  - [forward_node, sun1]
  - [ring1_carrier2, low_reverse_node]   # low/reverse clutch: r1c2 - block
  - [low_reverse_node, low_reverse_slip]
  - [low_reverse_slip, low_reverse]
  - [low_reverse_slip, low_reverse_drag]
  - [low_reverse_node, block]
  - [sun2, band_node]              # 2-4 band: sun 2 - block
  - [band_node, band_slip]
  - [band_slip, band]
  - [band_slip, band_drag]
  - [band_node, block]
  - [input_shaft, direct_node]     # direct clutch: turbine - r1c2
  - [direct_node, direct_slip]
  - [direct_slip, direct]
  - [direct_slip, direct_drag]
  - [direct_node, ring1_carrier2]
  - [input_shaft, reverse_node]    # reverse clutch: turbine - sun 2
  - [reverse_node, reverse_slip]
  - [reverse_slip, reverse]
  - [reverse_slip, reverse_drag]
  - [reverse_node, sun2]
simulation: {t_end: 1}
