# expect: 1-junction 'wheel': causal conflict: its flow is imposed by both 'road' and 'belt'
name: conflict
elements:
  road:  {type: Sf, flow: 1.0}
  belt:  {type: Sf, flow: 2.0}
  wheel: {type: '1'}
  mass:  {type: I, inertia: 1.0}
bonds:
  - [road, wheel]
  - [belt, wheel]
  - [wheel, mass]
