# Final drive, open differential and half shafts (seed 000 §3.2.3). The differential's carrier
# turns at the mean of the two wheels' speeds and splits its torque equally:
#   w_c = (w_L + w_R) / 2,  T_L = T_R = T_c / 2   (a TF of ratio 2 into a 0-junction)
# Each half shaft is a torsional spring-damper between the differential and its wheel.
#   w_in = R_FD w_c;  T_shaft = k_s theta + c_s dtheta/dt
# Bearing and gear-mesh drag at the pinion, spin and a share of the torque carried:
#   T_drag = (T_0 + (1 - eta) |T_in|) tanh(w_in / 1 rad/s) + c w_in
# (T_in the signal input_torque [N m], the torque into the pinion from upstream states; default 0).
name: final_drive
parameters:
  R_FD: 3.945       # final drive ratio
  k_s: 6000         # torsional stiffness of one half shaft [N m/rad]
  c_s: 30           # its damping [N m s/rad]
  T_0: 1.0          # pinion drag torque [N m]
  c_drag: 0.003     # its viscous part [N m s/rad]
  eta: 1.0          # the hypoid mesh's efficiency on the torque (1: no such loss)
signals:
  input_torque: 0
  axle_torque: shaft_left.e + shaft_right.e   # both half shafts' torque [N m]
elements:
  pinion:  {type: '1'}
  drag:    {type: R, effort: "(T_0 + (1 - eta)*abs(input_torque))*tanh(f/1.0) + c_drag*f"}
  ring:    {type: TF, ratio: 1/R_FD}   # T_in = T_c / R_FD, w_c = w_in / R_FD
  carrier: {type: '1'}
  split:   {type: TF, ratio: 2}        # T_c = 2 T_side (e_in = 2 e_out), w_L + w_R = 2 w_c (f_out = 2 f_in)
  gears:   {type: '0'}                 # the side gears' common torque T_c / 2
  inboard_left:  {type: '1'}           # left side gear speed w_L'
  inboard_right: {type: '1'}
  hub_left:      {type: '0'}           # left shaft torque; wheel-side speed
  hub_right:     {type: '0'}
  twist_left:    {type: '1'}
  twist_right:   {type: '1'}
  shaft_left:    {type: C, stiffness: k_s}
  shaft_right:   {type: C, stiffness: k_s}
  damping_left:  {type: R, resistance: c_s}
  damping_right: {type: R, resistance: c_s}
  outboard_left:  {type: '0'}
  outboard_right: {type: '0'}
bonds:
  - [pinion, drag]
  - [pinion, ring]
  - [ring, carrier]
  - [carrier, split]
  - [split, gears]
  - [gears, inboard_left]
  - [gears, inboard_right]
  - [inboard_left, hub_left]
  - [inboard_right, hub_right]
  - [hub_left, twist_left]
  - [hub_right, twist_right]
  - [twist_left, shaft_left]
  - [twist_left, damping_left]
  - [twist_right, shaft_right]
  - [twist_right, damping_right]
  - [hub_left, outboard_left]
  - [hub_right, outboard_right]
ports:
  input: {element: pinion, domain: rotational}
  left:  {element: outboard_left, domain: rotational}
  right: {element: outboard_right, domain: rotational}
simulation: {t_end: 1}
