# expect: 2:1: expected a scenario (a map with schema_version, parts, solver, ...), got '$ a mesh, not a scenario GRID,1,,0.,0.,0...'
$ a mesh, not a scenario
GRID,1,,0.,0.,0.
GRID,2,,0.05,0.,0.
GRID,3,,0.1,0.,0.
