# final_drive.yaml with the transmission's lumped backlash in its half shafts (seed 003 §VII, Fig. 13,
# Deur et al.: "only a single backlash element alpha_b"): each shaft's twist passes a free play of
# +-alpha_b before its spring and damper take the torque (the driveline's lash, gears and splines,
# lumped where the compliance is),
#   T_shaft = k_s (theta - alpha_b sgn theta) + c_s dtheta/dt   for |theta| > alpha_b
#   T_shaft = c_free dtheta/dt                                   within the free play
# The damper acts in contact; within the play only the splines' oil film, c_free (chosen, a few N m
# at the twist rates of a lash crossing). It also keeps the open differential's massless side gears
# determined: with both shafts in their play and nothing on the twist, their split would be any.
# The contact events stop the step where a contact begins or ends (as examples/backlash.yaml).
# alpha_b is chosen (the seed gives no number): 2 alpha_b = 0.03 rad at the half shaft, about 1.7 deg,
# a worn-in front-drive driveline.
name: final_drive_backlash
base: final_drive.yaml
parameters:
  alpha_b: 0.015    # half the free play at each half shaft [rad]
  c_free: 0.5       # damping within the play [N m s/rad]
elements:
  shaft_left:    {type: C, effort: "k_s*(q - alpha_b) if q > alpha_b else (k_s*(q + alpha_b) if q < -alpha_b else 0)"}
  shaft_right:   {type: C, effort: "k_s*(q - alpha_b) if q > alpha_b else (k_s*(q + alpha_b) if q < -alpha_b else 0)"}
  damping_left:  {type: R, effort: "(c_s if abs(shaft_left.q) > alpha_b else c_free)*f"}
  damping_right: {type: R, effort: "(c_s if abs(shaft_right.q) > alpha_b else c_free)*f"}
events:
  contact_left:  {when: abs(shaft_left.q) - alpha_b, direction: both}
  contact_right: {when: abs(shaft_right.q) - alpha_b, direction: both}
