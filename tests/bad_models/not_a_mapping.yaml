# expect: line 2: a model file is a mapping of sections
- road
- wheel
