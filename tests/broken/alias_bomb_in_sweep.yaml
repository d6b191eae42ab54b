# broken on purpose: tests/test_broken_scenarios.py
# key: 
# expect: the document expands to \d+ values \(aliases used over and over\); at most 1000000
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
sweep:
  parameters:
    a: {values: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}
    b: {values: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]}
    c: {values: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]}
    d: {values: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]}
    e: {values: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]}
    f: {values: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]}   # <- error
