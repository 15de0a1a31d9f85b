# expect: 4:1: YAML syntax error: a tab in the indentation (YAML indents with spaces only; replace the tab with spaces)
schema_version: 1
parts:
	crank: {type: rigid, mass: 1, center_of_mass: [0, 0, 0], inertia: [1, 1, 1]}
solver: {step_size: 1e-4, end_time: 0.01}
