# Final drive, open differential and half shafts (seed 000 §3.2.3): the final drive ratio, then
# the two half shafts as one torsional spring-damper (straight-line driving: the open differential
# splits the torque equally, so both driven wheels turn alike and are lumped).
#   w_in = R_FD w_shaft;  T_shaft = k_s theta + c_s dtheta/dt  (both shafts together)
name: final_drive
parameters:
  R_FD: 3.945       # final drive ratio
  k_s: 12000        # two half shafts' torsional stiffness [N m/rad]
  c_s: 60           # their damping [N m s/rad]
elements:
  pinion:  {type: '1'}
  ring:    {type: TF, ratio: 1/R_FD}   # T_in = T_out / R_FD, w_out = w_in / R_FD
  inboard: {type: '0'}                # the shafts' torque; differential-side speed
  outboard: {type: '0'}               # the same torque; wheel-side speed
  twist:   {type: '1'}                # twist rate: inboard minus outboard speed
  shafts:  {type: C, stiffness: k_s}
  shaft_damping: {type: R, resistance: c_s}
bonds:
  - [pinion, ring]
  - [ring, inboard]
  - [inboard, twist]
  - [inboard, outboard]
  - [twist, shafts]
  - [twist, shaft_damping]
ports:
  input:  {element: pinion, domain: rotational}
  output: {element: outboard, domain: rotational}
simulation: {t_end: 1}
