# expect: submodel_cycle_b.yaml -> submodel_cycle_a.yaml -> submodel_cycle_b.yaml
name: cycle_b
elements:
  j: {type: '0'}
submodels:
  inner: {file: submodel_cycle_a.yaml}
bonds:
  - [inner.x, j]
ports:
  x: {element: j, domain: electrical}
