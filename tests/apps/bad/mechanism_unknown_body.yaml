# Bad input for the CLI tests: a platform that is not a rigid body of the model (with a suggestion).
pkmfe: 1
name: tripod-3rps-mechanism
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  lower: {shape: tube, d: 0.030, t: 0.003}
  upper: {shape: circle, d: 0.020}
nodes:
  # base body attachment points and the coincident lower ends of the legs
  base1: [0, 0.3, 0]
  base2: [-0.259807621135, -0.15, 0]
  base3: [0.259807621135, -0.15, 0]
  leg1_bottom: [0, 0.3, 0]
  leg2_bottom: [-0.259807621135, -0.15, 0]
  leg3_bottom: [0.259807621135, -0.15, 0]
  # prismatic joints at mid-leg: top of the lower tube and bottom of the upper rod
  leg1_tube_top: [0, 0.225, 0.25]
  leg2_tube_top: [-0.1948557158515, -0.1125, 0.25]
  leg3_tube_top: [0.1948557158515, -0.1125, 0.25]
  leg1_rod_bottom: [0, 0.225, 0.25]
  leg2_rod_bottom: [-0.1948557158515, -0.1125, 0.25]
  leg3_rod_bottom: [0.1948557158515, -0.1125, 0.25]
  # upper ends of the legs and the coincident platform attachment points
  leg1_top: [0, 0.15, 0.5]
  leg2_top: [-0.129903810568, -0.075, 0.5]
  leg3_top: [0.129903810568, -0.075, 0.5]
  platform1: [0, 0.15, 0.5]
  platform2: [-0.129903810568, -0.075, 0.5]
  platform3: [0.129903810568, -0.075, 0.5]
beams:
  - {name: leg1_tube, nodes: [leg1_bottom, leg1_tube_top], section: lower, material: steel,
     elements: 4}
  - {name: leg2_tube, nodes: [leg2_bottom, leg2_tube_top], section: lower, material: steel,
     elements: 4}
  - {name: leg3_tube, nodes: [leg3_bottom, leg3_tube_top], section: lower, material: steel,
     elements: 4}
  - {name: leg1_rod, nodes: [leg1_rod_bottom, leg1_top], section: upper, material: steel,
     elements: 4}
  - {name: leg2_rod, nodes: [leg2_rod_bottom, leg2_top], section: upper, material: steel,
     elements: 4}
  - {name: leg3_rod, nodes: [leg3_rod_bottom, leg3_top], section: upper, material: steel,
     elements: 4}
rigid_bodies:
  - {name: base, fixed: true, nodes: [base1, base2, base3]}
  - {name: platform, mass: 5.0, com: [0, 0, 0.5], inertia: [0.03, 0.03, 0.056, 0, 0, 0],
     nodes: [platform1, platform2, platform3]}
joints:
  # revolute at the base, axis tangent to the base circle
  - {name: r1, type: revolute, nodes: [base1, leg1_bottom], axis: [-1, 0, 0]}
  - {name: r2, type: revolute, nodes: [base2, leg2_bottom], axis: [0.5, -0.866025403784, 0]}
  - {name: r3, type: revolute, nodes: [base3, leg3_bottom], axis: [0.5, 0.866025403784, 0]}
  # elastic prismatic actuators along the legs (axis P_i - B_i)
  - {name: p1, type: prismatic, nodes: [leg1_tube_top, leg1_rod_bottom],
     axis: [0, -0.15, 0.5], actuation: {stiffness: 2.0e7},
     mass: {left: {m: 0.4}, right: {m: 0.8}}}
  - {name: p2, type: prismatic, nodes: [leg2_tube_top, leg2_rod_bottom],
     axis: [0.129903810568, 0.075, 0.5], actuation: {stiffness: 2.0e7},
     mass: {left: {m: 0.4}, right: {m: 0.8}}}
  - {name: p3, type: prismatic, nodes: [leg3_tube_top, leg3_rod_bottom],
     axis: [-0.129903810568, 0.075, 0.5], actuation: {stiffness: 2.0e7},
     mass: {left: {m: 0.4}, right: {m: 0.8}}}
  # spherical joints at the platform
  - {name: s1, type: spherical, nodes: [leg1_top, platform1]}
  - {name: s2, type: spherical, nodes: [leg2_top, platform2]}
  - {name: s3, type: spherical, nodes: [leg3_top, platform3]}
loads:
  - name: tool_load
    forces: [{body: platform, F: [50, 0, -200], M: [0, 0, 5]}]
  - name: self_weight
    gravity: [0, 0, -9.81]
analysis:
  static: {}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
mechanism:
  platform: platfrom
  task: [z, rx, ry]          # the platform's free coordinates (x, y, rz follow the legs)
  actuated: [p1, p2, p3]     # the prismatic actuators (m, relative to the written legs)
  limits: {p1: [-0.08, 0.08], p2: [-0.08, 0.08], p3: [-0.08, 0.08]}
# position: of the platform's centre of mass (its x, y are not task coordinates: they follow);
# rpy: roll and pitch of the platform from its written orientation (rad).
pose: {position: [0, 0, 0.52], rpy: [0.05, -0.03, 0]}
sweep: {z: [0.46, 0.56, 0.02]}
