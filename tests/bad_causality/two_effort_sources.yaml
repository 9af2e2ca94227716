# expect: 0-junction 'rail': causal conflict: its effort is imposed by both 'pump' and 'tank'
name: conflict
elements:
  pump:  {type: Se, effort: 3e5}
  tank:  {type: Se, effort: 1e5}
  rail:  {type: '0'}
  line:  {type: C, compliance: 1e-9}
bonds:
  - [pump, rail]
  - [tank, rail]
  - [rail, line]
