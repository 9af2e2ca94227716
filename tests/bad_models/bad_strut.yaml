# expect: line 10: element 'spring': unknown law 'stifness' for C
name: bad_strut
parameters:
  k: 20000
  c: 100
elements:
  lower:  {type: '0'}
  upper:  {type: '0'}
  travel: {type: '1'}
  spring: {type: C, stifness: k}
  damper: {type: R, resistance: c}
bonds:
  - [lower, travel]
  - [lower, upper]
  - [travel, spring]
  - [travel, damper]
ports:
  bottom: {element: lower, domain: translational}
  top:    {element: upper, domain: translational}
