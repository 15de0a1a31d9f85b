# Valid for the schema, refused by the plugin's create(): a braking profile that accelerates.
schema_version: 1
parts:
  crank: {type: rigid, mass: 1, center_of_mass: [0, 0, 0], inertia: [1e-3, 1e-3, 2e-3]}
joints:
  main: {type: revolute, parts: [crank, ground], at: [0, 0, 0], axis: [0, 0, 1]}
engine: {crank_joint: main, cylinder_axis: [1, 0, 0]}
plugins:
  brake:
    plugin: ftb.dyno_brake
    parameters: {mode: profile, start_speed: 8000 rpm, end_speed: 14500 rpm, duration: 0.8 s}
forces:
  brake_torque: {type: joint_torque, joint: main, value: brake.torque}
solver: {step_size: 1e-4, end_time: 0.01}
