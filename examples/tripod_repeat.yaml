# A symmetric tripod written with `repeat` (docs/model-format.md "Repetition"): one leg is
# written once and read three times, turned by 0, 120 and 240 degrees about the z axis. Each
# leg: a base node clamped to the ground, a revolute joint about the leg's tangential axis
# (the hinge), a tube to the platform, a motor body with an off-diagonal inertia on the hinge
# and a point mass at the platform attachment. The platform is a rigid body on the three leg
# tops. Every vector of the leg (positions, com, inertia, joint axis, force) is turned with it.
#
# Generated names: base_1, foot_1, top_1, leg_1 (beam), motor_1, hinge_1 ... for k = 1, 2, 3.
# Checks: the structure has a threefold symmetry, so its sway modes come in equal pairs; the
# reactions of `push` sum to the three turned forces (horizontal parts cancel: 3 x -20 N in z).
#
#   pkmfe solve examples/tripod_repeat.yaml --out out/tripod_repeat
#   pkmfe solve examples/tripod_repeat.yaml --set H=0.6
pkmfe: 1
name: tripod-repeat
parameters:
  R: 0.30     # m, radius of the base hinges
  r: 0.08     # m, radius of the platform attachments
  H: 0.50     # m, height of the platform
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  tube: {shape: tube, d: 0.03, t: 0.003}
nodes:
  centre: [0, 0, H]
rigid_bodies:
  - {name: platform, mass: 4, com: [0, 0, H], inertia: [0.02, 0.02, 0.035],
     nodes: [centre, top_1, top_2, top_3]}
repeat:
  - name: leg
    copies: 3                            # copy k turned by 2 pi (k - 1) / 3 about the axis
    about: {axis: [0, 0, 1], point: [0, 0, 0]}
    nodes:
      base: [R, 0, 0]
      foot: [R, 0, 0]
      top: [r, 0, H]
    beams:
      - {name: leg, nodes: [foot, top], section: tube, material: steel, elements: 8,
         up: [0, 1, 0]}
    rigid_bodies:
      - {name: motor, mass: 1.5, com: [R, 0.03, 0.04],
         inertia: [0.002, 0.003, 0.004, 0.0004, 0.0002, 0.0001], nodes: [foot]}
    joints:
      - {name: hinge, type: revolute, nodes: [base, foot], axis: [0, 1, 0],
         actuation: {stiffness: 2e4}}
    supports:
      base: fixed
    masses:
      top: {m: 0.2, J: [1e-5, 2e-5, 3e-5]}
    loads:
      - name: push                       # forces added to the top-level case 'push'
        forces: [{node: top, F: [10, 5, -20]}]
loads:
  - {name: push, gravity: [0, 0, 0]}
  - name: pz
    forces: [{body: platform, F: [0, 0, -100]}]
analysis:
  static: {}
  modal: {modes: 8}
  cartesian_stiffness: {body: platform}
