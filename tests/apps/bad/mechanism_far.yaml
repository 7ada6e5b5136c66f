# Bad input for the CLI tests: a pose far outside the Delta's workspace (below the reach of its arms and rods).
pkmfe: 1
name: delta-mechanism
parameters:
  base_radius: 0.20         # m, base centre to each actuated axis
  platform_radius: 0.05     # m, platform centre to the middle of each lower bar
  arm_length: 0.35          # m, actuated axis to the middle of the elbow bar
  forearm_length: 0.80      # m, the rods, joint centre to joint centre
  forearm_width: 0.10       # m, distance of the two rods of a parallelogram
  home_z: -0.80             # m, height of the platform centre as written
  arm_diameter: 0.050       # m, upper arm tube
  arm_wall: 0.003           # m
  rod_diameter: 0.016       # m, forearm rod tube
  rod_wall: 0.0015          # m
  elbow_mass: 0.15          # kg, each elbow bar (rigid body)
  platform_mass: 0.40       # kg
  actuator_stiffness: 1.0e5 # N m/rad, each actuated revolute
  arm_elements: 3
  rod_elements: 2
  # The written configuration (the family's closed-form inverse kinematics at the home pose):
  # in leg 1's plane, C - A = (X, 0, Z); |B - C| = forearm_length gives the arm angle q0.
  X: platform_radius - base_radius
  Z: home_z
  rho: sqrt(X^2 + Z^2)
  q0: -atan2(Z, X) - acos((arm_length^2 + rho^2 - forearm_length^2) / (2*arm_length*rho))
  Bx: base_radius + arm_length*cos(q0)      # the elbow B = (Bx, 0, Bz)
  Bz: -arm_length*sin(q0)
  w2: forearm_width/2
materials:
  aluminium: {E: 70e9, nu: 0.3, rho: 2700}   # 6061-T6
  carbon: {E: 110e9, nu: 0.3, rho: 1550}     # pultruded carbon-fibre tube, axial modulus
sections:
  arm: {shape: tube, d: arm_diameter, t: arm_wall}
  rod: {shape: tube, d: rod_diameter, t: rod_wall}
nodes: {}                   # every node is a leg's (repeat)
rigid_bodies:
  - {name: base, fixed: true, nodes: [base.A1, base.A2, base.A3]}
  - {name: platform, mass: platform_mass, com: [0, 0, home_z], inertia: [2.5e-4, 2.5e-4, 5.0e-4],
     nodes: [platform.C1a, platform.C1b, platform.C2a, platform.C2b, platform.C3a, platform.C3b]}
repeat:
  - name: leg
    copies: 3                                 # copy k turned by 2 pi (k - 1) / 3 about z
    about: {axis: [0, 0, 1], point: [0, 0, 0]}
    nodes:
      'base.A{k}': [base_radius, 0, 0]
      'leg{k}.arm_a': [base_radius, 0, 0]
      'leg{k}.arm_b': [Bx, 0, Bz]
      'leg{k}.elbow1': [Bx, w2, Bz]
      'leg{k}.elbow2': [Bx, -w2, Bz]
      'leg{k}.rod1_a': [Bx, w2, Bz]
      'leg{k}.rod1_b': [platform_radius, w2, home_z]
      'leg{k}.rod2_a': [Bx, -w2, Bz]
      'leg{k}.rod2_b': [platform_radius, -w2, home_z]
      'platform.C{k}a': [platform_radius, w2, home_z]
      'platform.C{k}b': [platform_radius, -w2, home_z]
    beams:
      - {name: 'leg{k}.arm', nodes: ['leg{k}.arm_a', 'leg{k}.arm_b'], section: arm,
         material: aluminium, elements: arm_elements, up: [0, 1, 0]}
      - {name: 'leg{k}.rod1', nodes: ['leg{k}.rod1_a', 'leg{k}.rod1_b'], section: rod,
         material: carbon, elements: rod_elements, up: [0, 1, 0]}
      - {name: 'leg{k}.rod2', nodes: ['leg{k}.rod2_a', 'leg{k}.rod2_b'], section: rod,
         material: carbon, elements: rod_elements, up: [0, 1, 0]}
    rigid_bodies:
      # a thin bar along y: m w^2 / 12 about x and z
      - {name: 'leg{k}.elbow', mass: elbow_mass, com: [Bx, 0, Bz],
         inertia: ['elbow_mass*forearm_width^2/12', 0, 'elbow_mass*forearm_width^2/12'],
         nodes: ['leg{k}.arm_b', 'leg{k}.elbow1', 'leg{k}.elbow2']}
    joints:
      - {name: 'leg{k}.R1', type: revolute, nodes: ['leg{k}.arm_a', 'base.A{k}'], axis: [0, 1, 0],
         actuation: {stiffness: actuator_stiffness}}
      # universal: axis 1 (e) on the elbow bar, axis 2 (u x e) on the rod
      - {name: 'leg{k}.U1', type: universal, nodes: ['leg{k}.rod1_a', 'leg{k}.elbow1'],
         axes: [[0, 1, 0], [Bz - home_z, 0, platform_radius - Bx]]}
      - {name: 'leg{k}.S1', type: spherical, nodes: ['platform.C{k}a', 'leg{k}.rod1_b']}
      - {name: 'leg{k}.U2', type: universal, nodes: ['leg{k}.rod2_a', 'leg{k}.elbow2'],
         axes: [[0, 1, 0], [Bz - home_z, 0, platform_radius - Bx]]}
      - {name: 'leg{k}.S2', type: spherical, nodes: ['platform.C{k}b', 'leg{k}.rod2_b']}
loads:
  - name: fx_1000N                            # as the family's: 1000 N along x on the platform
    forces: [{body: platform, F: [1000, 0, 0]}]
  - name: self_weight
    gravity: [0, 0, -9.81]
analysis:
  static: {}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
mechanism:
  platform: platform
  task: [x, y, z]                             # the platform only translates
  actuated: [leg1.R1, leg2.R1, leg3.R1]       # arm angles from the written q0 (rad)
  # The family's arm angle range [-45, 90] deg below the horizontal, relative to q0.
  limits: {leg1.R1: [-45*deg - q0, 90*deg - q0], leg2.R1: [-45*deg - q0, 90*deg - q0],
           leg3.R1: [-45*deg - q0, 90*deg - q0]}
pose: {position: [0, 0, -2.0]}
sweep: {x: [-0.2, 0.2, 0.1], y: [-0.2, 0.2, 0.1], z: [-0.9, -0.7, 0.1]}
