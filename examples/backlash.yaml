# A mass in a backlash gap: it moves freely over +-gap and meets a stiff contact spring at each end.
# The dead-zone law is continuous, so the model never switches structure; the two contact events
# (no assignments) make the solver stop exactly where a contact begins or ends.
# Closed form (docs/events.md): from the centre at v0, contact after gap/v0, each contact lasts half a
# period of the contact spring, pi*sqrt(m/k), and the mass leaves at -v0 (no loss): the motion repeats
# every 4*gap/v0 + 2*pi*sqrt(m/k).
name: backlash
parameters:
  m: 1.0         # mass [kg]
  k: 1.0e5       # contact stiffness [N/m]
  gap: 0.01      # half the free play [m]
  v0: 0.5        # initial speed [m/s]
elements:
  mass:    {type: I, inertia: m, p0: m*v0}
  node:    {type: '1'}
  contact: {type: C, effort: "k*(q - gap) if q > gap else (k*(q + gap) if q < -gap else 0)"}
bonds:
  - [node, mass]
  - [node, contact]
events:
  right: {when: contact.q - gap, direction: both}
  left:  {when: contact.q + gap, direction: both}
simulation:
  t_end: 0.5
  method: rk4
  dt: 1.0e-4
  output_dt: 1.0e-3
