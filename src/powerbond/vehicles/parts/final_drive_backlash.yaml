# final_drive.yaml with the driveline's backlash lumped into one element (seed 003 §VII, Fig. 13,
# Deur et al.: "only a single backlash element alpha_b"): the gears' and splines' free play and the two
# half shafts' compliance in one twist at the differential's carrier, and the wheels on the side
# gears (docs/control-oriented.md §15):
#   theta = integral(w_c - (w_L + w_R)/2) dt          the carrier's twist against the wheels' mean
#   T_c = 2 k_s (theta - alpha_b sgn theta) + 2 c(theta) dtheta/dt   for |theta| > alpha_b
#   T_c = 2 c_free dtheta/dt                                          within the free play
#   c(theta) = c_free + (c_s - c_free) clamp((|theta| - alpha_b)/delta_c, 0, 1)
#   T_L = T_R = T_c / 2                                               (the open differential)
# Two half shafts of k_s in parallel at the carrier are 2 k_s on the mean twist, and a play of
# +-alpha_b in each, taken up together, is +-alpha_b on it: with both wheels alike this is the
# per-shaft lash exactly. A lash in each shaft behind an open differential is not: with massless
# side gears a shaft in its play while the other is in contact crosses it at T / c_free, a contact
# every few milliseconds at light load.
# Within the play only the splines' oil film acts, c_free (chosen, a few N m at the twist rates of
# a lash crossing). In contact the damping is taken up over the first delta_c of twist, so the torque
# is continuous in the states (a damper switched on at the touch would jump to c_s dtheta/dt, and
# pull at the release) and a fixed step needs no event to step across a contact.
# alpha_b is chosen (the seed gives no number): 2 alpha_b = 0.03 rad at the half shafts, about 1.7
# deg, a worn-in front-drive driveline. Pinion drag as final_drive.yaml:
#   T_drag = (T_0 + (1 - eta) |T_in|) tanh(w_in / 1 rad/s) + c w_in
name: final_drive_backlash
parameters:
  R_FD: 3.945       # final drive ratio
  k_s: 6000         # torsional stiffness of one half shaft [N m/rad]
  c_s: 30           # its damping [N m s/rad]
  alpha_b: 0.015    # half the free play, on the half shafts' twist [rad]
  c_free: 0.5       # one shaft's damping within the play [N m s/rad]
  delta_c: 0.006    # the twist into contact over which its damping is taken up [rad] (2 k_s delta_c = 72 N m)
  T_0: 1.0          # pinion drag torque [N m]
  c_drag: 0.003     # its viscous part [N m s/rad]
  eta: 1.0          # the hypoid mesh's efficiency on the torque (1: no such loss)
signals:
  input_torque: 0
  axle_torque: lash.e + damping.e   # both half shafts' torque [N m] (each carries half)
elements:
  pinion:  {type: '1'}
  drag:    {type: R, effort: "(T_0 + (1 - eta)*abs(input_torque))*tanh(f/1.0) + c_drag*f"}
  ring:    {type: TF, ratio: 1/R_FD}   # T_in = T_c / R_FD, w_c = w_in / R_FD
  carrier: {type: '1'}
  shafts:  {type: '0'}                 # the torque T_c through the play and both shafts
  twist:   {type: '1'}                 # dtheta/dt = w_c - (w_L + w_R)/2
  lash:    {type: C, effort: "2*k_s*(q - alpha_b) if q > alpha_b else (2*k_s*(q + alpha_b) if q < -alpha_b else 0)"}
  damping: {type: R, effort: "2*(c_free + (c_s - c_free)*clamp((abs(lash.q) - alpha_b)/delta_c, 0, 1))*f"}
  sides:   {type: '1'}                 # the side gears' mean speed (w_L + w_R)/2
  split:   {type: TF, ratio: 2}        # T_c = 2 T_side (e_in = 2 e_out), w_L + w_R = 2 w_c (f_out = 2 f_in)
  gears:   {type: '0'}                 # the side gears' common torque T_c / 2
  outboard_left:  {type: '0'}
  outboard_right: {type: '0'}
bonds:
  - [pinion, drag]
  - [pinion, ring]
  - [ring, carrier]
  - [carrier, shafts]
  - [shafts, twist]
  - [twist, lash]
  - [twist, damping]
  - [shafts, sides]
  - [sides, split]
  - [split, gears]
  - [gears, outboard_left]
  - [gears, outboard_right]
ports:
  input: {element: pinion, domain: rotational}
  left:  {element: outboard_left, domain: rotational}
  right: {element: outboard_right, domain: rotational}
simulation: {t_end: 1}
