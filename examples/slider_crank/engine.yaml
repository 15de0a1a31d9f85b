# A whole test-bench sequence on the rigid slider-crank — every engine plugin in one run.
#
# What it shows: the five phases of the paper's benchmark run (DESIGN.md §5) on the rigid
# single-cylinder engine of rigid.yaml with a free crank, driven only by plugins loaded from the
# shipped plugin folder and wired by signals:
#   ftb.starter           electric starter: PID on a limited ramp through a DC motor (current,
#                         voltage, power, energy), disengaged by a phase
#   ftb.cylinder_pressure the paper's pressure law (eqs. 13-18) on the piston, ignition latched
#                         per cycle
#   ftb.rev_limiter       ignition cut at 14,500 r/min with 200 r/min hysteresis
#   ftb.switch            ignition = fuel_on AND limiter.ignition
#   ftb.dyno_brake (x2)   a dynamometer holding 9000 r/min, then the "virtual tyre braking"
#                         profile 14,500 -> 8000 r/min in 0.8 s at full throttle
#   ftb.filter            the crank speed low-passed at 50 Hz (cycle-averaged speed)
# Phases: (1) starter to 3000 r/min, compression only; (2) fuel on, starter off, the engine
# accelerates; (3) the dyno catches it at 9000 r/min and holds it (the dyno's torque is the
# engine's); (4) dyno off, the engine runs into the rev limiter; (5) braking profile with the
# throttle open. No friction is modelled: the engine's net torque is its indicated torque.
#
# Run it:   ftb run examples/slider_crank/engine.yaml -o out/engine
schema_version: 1
title: Rigid slider-crank, starter - combustion - dyno hold - rev limiter - braking

# 1. Parts (as in rigid.yaml; the crank carries the flywheel and the starter's rotor).
parts:
  crank:
    type: rigid
    mass: 1.5 kg
    center_of_mass: [0, 0, 0]
    inertia: [1.5e-3, 1.5e-3, 3.0e-3]
  rod:
    type: rigid
    mass: 173 g
    center_of_mass: [56.9 mm, 0, 0]
    inertia: [2.0e-5, 1.25e-4, 1.3e-4]
  piston:
    type: rigid
    mass: 192 g
    center_of_mass: [131.9 mm, 0, 0]
    inertia: [1.2e-4, 1.0e-4, 1.0e-4]

# 2. Joints: the crank turns freely in its main bearing.
joints:
  main_bearing: {type: revolute, parts: [crank, ground], at: [0, 0, 0], axis: [0, 0, 1]}
  big_end: {type: revolute, parts: [rod, crank], at: [26.9 mm, 0, 0], axis: [0, 0, 1]}
  small_end: {type: revolute, parts: [piston, rod], at: [131.9 mm, 0, 0], axis: [0, 0, 1]}
  cylinder: {type: prismatic, parts: [piston, ground], at: [131.9 mm, 0, 0], axis: [1, 0, 0]}

# 3. Engine: crank angle 0 is the TDC that starts the intake stroke.
engine:
  crank_joint: main_bearing
  tdc_angle: 0
  first_tdc: intake
  cylinder_axis: [1, 0, 0]

# 4. Signals the phases switch.
signals:
  starter_on: 0
  fuel_on: 0
  dyno_on: 0
  brake_on: 0

# 5. Plugin instances and their wiring.
plugins:
  starter:
    plugin: ftb.starter
    parameters:
      target_speed: 3000 rpm
      ramp_rate: 2500             # rad/s^2 of the speed reference
      kp: 3 N*m/(rad/s)
      ki: 100 N*m/rad
      max_torque: 25 N*m
      min_torque: -25 N*m         # a starter-generator
      gear_ratio: 3
      torque_constant: 0.03 N*m/A
      back_emf_constant: 0.03 V*s/rad
      resistance: 50 mohm
      supply_voltage: 48 V
    inputs: {enable: starter_on}
  limiter:
    plugin: ftb.rev_limiter
    parameters: {limit_speed: 14500 rpm, hysteresis: 200 rpm}
  ignition:
    plugin: ftb.switch
    parameters: {operation: and}
    inputs: {a: fuel_on, b: limiter.ignition}
  pressure:
    plugin: ftb.cylinder_pressure
    parameters: {P3: 11.5 MPa, mu3: 373 deg, sigma3: 20 deg, n: 6, P3_limited: 1.2 MPa,
                 piston_area: 4633 mm^2,
                 motored_shape: symmetric}   # a cut cycle does no net work (see the plugin)
    inputs: {ignition: ignition.output}
  dyno:
    plugin: ftb.dyno_brake
    parameters: {mode: speed, target_speed: 9000 rpm, kp: 0.2, ki: 10}
    inputs: {enable: dyno_on}
  brake:
    plugin: ftb.dyno_brake
    parameters: {mode: profile, start_speed: 14500 rpm, end_speed: 8000 rpm, duration: 0.8 s,
                 kp: 0.5, ki: 20}
    inputs: {enable: brake_on}
  speed_filter:
    plugin: ftb.filter
    parameters: {type: lowpass2, cutoff_frequency: 50 Hz}
    inputs: {input: crank_speed}
forces:
  starter_torque: {type: joint_torque, joint: main_bearing, value: starter.torque}
  dyno_torque: {type: joint_torque, joint: main_bearing, value: dyno.torque}
  brake_torque: {type: joint_torque, joint: main_bearing, value: brake.torque}
  gas_force:
    type: force
    parts: [piston, ground]
    points: [[131.9 mm, 0, 0], [180 mm, 0, 0]]   # piston pin, cylinder head
    value: pressure.piston_force

# 6. Phases: the paper's five-phase run.
phases:
  - name: starter
    start: {time: 0}
    set: {starter_on: 1}
  - name: combustion
    start: {signal: crank_speed, above: 2950 rpm}
    set: {starter_on: 0, fuel_on: 1}
  - name: dyno_hold
    start: {signal: crank_speed, above: 9000 rpm}
    set: {dyno_on: 1}
  - name: to_limiter
    start: {after: 0.3}
    set: {dyno_on: 0}
  - name: braking
    start: {after: 0.25}
    set: {brake_on: 1}

# 7. Sensors, in CSV column order.
sensors:
  crank_speed: {type: signal, signal: crank_speed}
  crank_speed_filtered: {type: signal, signal: speed_filter.output}
  cycle_angle: {type: signal, signal: cycle_angle}
  cylinder_pressure: {type: signal, signal: pressure.cylinder_pressure}
  piston_force: {type: signal, signal: pressure.piston_force}
  ignition: {type: signal, signal: ignition.output}
  starter_torque: {type: signal, signal: starter.torque}
  starter_current: {type: signal, signal: starter.current}
  starter_energy: {type: signal, signal: starter.energy}
  dyno_torque: {type: signal, signal: dyno.torque}
  dyno_power: {type: signal, signal: dyno.power}
  brake_torque: {type: signal, signal: brake.torque}
  brake_reference: {type: signal, signal: brake.reference_speed}
  crank_acceleration: {type: signal, signal: crank_acceleration}
  big_end_force: {type: joint, joint: big_end, quantity: reaction_force}
  crank_kinetic_energy: {type: kinetic_energy, part: crank}
  rod_kinetic_energy: {type: kinetic_energy, part: rod}
  piston_kinetic_energy: {type: kinetic_energy, part: piston}

# 8. Solver: trapezoidal Newmark, modified Newton.
solver:
  integrator: newmark
  step_size: 5e-5
  end_time: 1.9
  newton:
    matrix_updates: 1
