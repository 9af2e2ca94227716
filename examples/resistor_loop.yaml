# An electrical network with an algebraic loop (a resistor field, Karnopp's classic case):
# a voltage source in series with R1 feeds a node with R2 to ground and a branch R3 + L.
# With R1 and R2 both fixed by the node's effort, the node voltage solves a linear loop.
name: resistor_loop
parameters:
  U: 12.0      # source voltage [V]
  R1: 10.0     # series resistance [ohm]
  R2: 20.0     # shunt resistance [ohm]
  R3: 5.0      # branch resistance [ohm]
  L: 0.1       # branch inductance [H]
elements:
  source: {type: Se, effort: U}
  series: {type: '1'}
  r1:     {type: R, resistance: R1}
  node:   {type: '0'}
  r2:     {type: R, resistance: R2}
  branch: {type: '1'}
  r3:     {type: R, resistance: R3}
  coil:   {type: I, inertia: L}
bonds:
  - [source, series]
  - [series, r1]
  - [series, node]
  - [node, r2]
  - [node, branch]
  - [branch, r3]
  - [branch, coil]
simulation:
  t_end: 0.1
