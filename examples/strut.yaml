# A suspension strut: a spring and a damper in parallel between two mounts, as a submodel with two
# translational ports (docs/submodels.md). Used by quarter_car.yaml and half_car_struts.yaml.
name: strut
description: >
  Spring and damper in parallel. The force F = k q + c dq/dt acts at both mounts, q is the
  compression; its rate is the velocity of the bottom mount minus that of the top mount (positive
  power flows in at the bottom port and on out of the top port).
parameters:
  k: 20000       # stiffness [N/m]
  c: 100         # damping [N s/m]
elements:
  lower:  {type: '0'}   # lower mount: the strut's force; the lower mount's velocity comes in here
  upper:  {type: '0'}   # upper mount: the same force; the upper mount's velocity
  travel: {type: '1'}   # compression rate: bottom minus top velocity
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
bonds:
  - [lower, travel]
  - [lower, upper]
  - [travel, spring]
  - [travel, damper]
ports:          # each takes one bond from the model that uses the strut; alone, both mounts are held still
  bottom: {element: lower, domain: translational}
  top:    {element: upper, domain: translational}
simulation: {t_end: 1}
