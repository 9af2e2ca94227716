# expect: line 7: submodel 'again': model files include each other in a cycle: submodel_includes_itself.yaml -> submodel_includes_itself.yaml
name: recursive
elements:
  j: {type: '0'}
  k: {type: '0'}
submodels:
  again: {file: submodel_includes_itself.yaml}
bonds:
  - [j, k]
