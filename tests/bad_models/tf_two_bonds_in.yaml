# expect: line 10: element 'lever' (TF): a TF or GY needs exactly one bond ending at it and one leaving it, it has 2 in and 0 out
name: lever
elements:
  push:  {type: Se, effort: "100*sin(t)"}
  pull:  {type: Se, effort: "50"}
  j:     {type: '1'}
  k:     {type: '1'}
  mass:  {type: I, inertia: 2}
  mass2: {type: I, inertia: 3}
  lever: {type: TF, ratio: 2}
bonds:
  - [push, j]
  - [j, mass]
  - [j, lever]
  - [pull, k]
  - [k, mass2]
  - [k, lever]
