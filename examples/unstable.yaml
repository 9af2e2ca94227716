# A model that blows up on purpose (a "negative resistor" feeding a capacitor): used by the tests to
# check that a blow-up stops with the time and the states named, and that what was computed is kept.
name: unstable
parameters:
  g: 2.0
elements:
  node: {type: '0'}
  cap:  {type: C, compliance: 1.0, q0: 1.0}
  amp:  {type: R, flow: "-g*e*(1 + e*e)"}
bonds:
  - [node, cap]
  - [node, amp]
simulation:
  t_end: 5
