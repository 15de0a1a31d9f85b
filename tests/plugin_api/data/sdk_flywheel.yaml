# The SDK test's bench (sdk_install_test.cmake): a flywheel in its main bearing, run up to
# 1000 r/min by the shipped starter ftb.speed_pi (from the installed plugin folder) against the
# Dahl bearing friction of the plugin template example.dahl_friction (built out of tree with
# find_package(ftb)). Both plugins are in the Newton loop through signals.
schema_version: 1
title: SDK test, flywheel with starter and template friction
parts:
  flywheel: {type: rigid, mass: 2 kg, center_of_mass: [0, 0, 0], inertia: [1.5e-3, 1.5e-3, 3e-3]}
joints:
  main_bearing: {type: revolute, parts: [flywheel, ground], at: [0, 0, 0], axis: [0, 0, 1]}
engine: {crank_joint: main_bearing, cylinder_axis: [1, 0, 0]}
plugins:
  starter:
    plugin: ftb.speed_pi
    # Closed loop 3e-3 s^2 + 0.5 s + 20 = 0: poles at -68 and -98 1/s, settled long before the
    # end; PI on an integrating plant follows the 2000 rad/s^2 ramp without lag.
    parameters: {target_speed: 1000 rpm, ramp_rate: 2000, kp: 0.5, ki: 20, max_torque: 10 N*m}
  bearing_friction:
    plugin: example.dahl_friction
    parameters: {coulomb_torque: 0.8 N*m, stiffness: 500 N*m/rad, viscous_coefficient: 0}
forces:
  starter_torque: {type: joint_torque, joint: main_bearing, value: starter.torque}
  friction_torque: {type: joint_torque, joint: main_bearing, value: bearing_friction.torque}
sensors:
  crank_speed: {type: signal, signal: crank_speed}
  starter_torque: {type: signal, signal: starter.torque}
  friction_torque: {type: signal, signal: bearing_friction.torque}
solver: {integrator: newmark, step_size: 1e-4, end_time: 0.25}
outputs: {interval: 1 ms}
