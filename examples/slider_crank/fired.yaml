# Fired slider-crank at a prescribed 9000 r/min — the gas force of the paper's pressure model.
#
# What it shows: the rigid slider-crank of rigid.yaml, driven at a constant 9000 r/min (the
# power band of the paper's CRF250R), with the cylinder pressure of the paper's eqs. (13)-(18)
# from the shipped plugin ftb.cylinder_pressure acting on the piston. The plugin reads the
# four-stroke cycle angle from its context (0 at the TDC that starts the intake stroke, firing
# TDC at 720 deg of crank angle here), returns the pressure and the piston force and their
# derivatives with respect to crank angle and speed (they go into the Newton matrix). The
# reaction moment of the driven main bearing is the torque the drive must absorb: its mean
# over whole cycles is minus the engine's indicated torque.
#
# Run it:   ftb run examples/slider_crank/fired.yaml -o out/fired
#           (the shipped plugin folder is found next to the ftb executable)
#
# Pressure parameters: P3 = 11.5 MPa at mu3 = 373 deg (13 deg ATDC), n = 6, piston area
# 4633 mm^2 (bore 76.8 mm), P3_limited = 1.2 MPa: the paper's values. Our documented choices
# (the paper gives no values): P1 = -50 kPa at 90 deg and P2 = +40 kPa at 630 deg (intake
# depression and exhaust back pressure, gauge), sigma1 = sigma2 = 30 deg, sigma3 = 20 deg (it
# gives this geometry a mean indicated torque of 30.4 N*m, against the 31.5 N*m at 9000 r/min
# the paper tunes its racing CRF250R to), N3 = 1 (the speed factor of the torque curve belongs
# to the CRF250R example).
schema_version: 1
title: Fired slider-crank, 9000 r/min, paper pressure model

# 1. Parts: mass, centre of mass and inertia tensor about it (world axes at t = 0).
parts:
  crank:
    type: rigid
    mass: 1.5 kg                 # balanced about its axis
    center_of_mass: [0, 0, 0]
    inertia: [1.5e-3, 1.5e-3, 2.0e-3]
  rod:
    type: rigid
    mass: 173 g
    center_of_mass: [56.9 mm, 0, 0]        # 30 mm from the big-end centre
    inertia: [2.0e-5, 1.25e-4, 1.3e-4]     # kg*m^2: about the rod axis, in-plane normal, z
  piston:
    type: rigid
    mass: 192 g                  # piston with pin and rings
    center_of_mass: [131.9 mm, 0, 0]
    inertia: [1.2e-4, 1.0e-4, 1.0e-4]

# 2. Joints: the crank is driven at a constant 9000 r/min (a dynamometer holding the speed).
joints:
  main_bearing:
    type: revolute
    parts: [crank, ground]
    at: [0, 0, 0]
    axis: [0, 0, 1]
    motion: {type: constant_speed, speed: 9000 rpm}
  big_end: {type: revolute, parts: [rod, crank], at: [26.9 mm, 0, 0], axis: [0, 0, 1]}
  small_end: {type: revolute, parts: [piston, rod], at: [131.9 mm, 0, 0], axis: [0, 0, 1]}
  cylinder: {type: prismatic, parts: [piston, ground], at: [131.9 mm, 0, 0], axis: [1, 0, 0]}

# 3. Engine: crank angle 0 is the TDC that starts the intake stroke; the cylinder points +x.
engine:
  crank_joint: main_bearing
  tdc_angle: 0
  first_tdc: intake
  cylinder_axis: [1, 0, 0]

# 4. The cylinder pressure: a plugin instance; its piston force pushes the piston pin away from
#    a point of the cylinder head on the cylinder axis (ground, beyond TDC).
plugins:
  pressure:
    plugin: ftb.cylinder_pressure
    parameters:
      P1: -50 kPa
      mu1: 90 deg
      sigma1: 30 deg
      P2: 40 kPa
      mu2: 630 deg
      sigma2: 30 deg
      P3: 11.5 MPa
      mu3: 373 deg
      sigma3: 20 deg
      n: 6
      P3_limited: 1.2 MPa
      piston_area: 4633 mm^2
      n3_coeffs: [1, 0, 0, 0]
forces:
  gas_force:
    type: force
    parts: [piston, ground]
    points: [[131.9 mm, 0, 0], [180 mm, 0, 0]]   # piston pin, cylinder head
    value: pressure.piston_force

# 5. Sensors, in CSV column order.
sensors:
  cycle_angle: {type: signal, signal: cycle_angle}
  crank_speed: {type: signal, signal: crank_speed}
  cylinder_pressure: {type: signal, signal: pressure.cylinder_pressure}
  piston_force: {type: signal, signal: pressure.piston_force}
  piston_position:               # pin distance from the crank axis along the cylinder axis
    type: point
    part: piston
    at: [131.9 mm, 0, 0]
    quantity: position
    direction: [1, 0, 0]
    origin: [0, 0, 0]
  drive_torque:                  # what the drive applies to hold 9000 r/min (about +z)
    type: joint
    joint: main_bearing
    quantity: reaction_moment
    direction: [0, 0, 1]
  big_end_force: {type: joint, joint: big_end, quantity: reaction_force}

# 6. Solver: trapezoidal Newmark with projection, modified Newton; 6 four-stroke cycles.
solver:
  integrator: newmark
  step_size: 5e-5
  end_time: 0.08
  newton:
    matrix_updates: 1
