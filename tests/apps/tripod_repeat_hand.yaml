# examples/tripod_repeat.yaml written out by hand: every rotated vector and tensor computed
# independently (plain Python: Q = rotation by 2 pi (k-1)/3 about z, I' = Q I Q^T), in the
# order in which the reader reads the repeat (the file's items, then the copies). Used by
# tests/io/input/model_reader_repeat_test.cpp: both files give the same results.json.
pkmfe: 1
name: tripod-repeat
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  tube: {shape: tube, d: 0.03, t: 0.003}
nodes:
  centre: [0, 0, 0.5]
  base_1: [0.3, 0.0, 0.0]
  foot_1: [0.3, 0.0, 0.0]
  top_1: [0.08, 0.0, 0.5]
  base_2: [-0.14999999999999994, 0.2598076211353316, 0.0]
  foot_2: [-0.14999999999999994, 0.2598076211353316, 0.0]
  top_2: [-0.03999999999999998, 0.06928203230275509, 0.5]
  base_3: [-0.15000000000000013, -0.2598076211353315, 0.0]
  foot_3: [-0.15000000000000013, -0.2598076211353315, 0.0]
  top_3: [-0.040000000000000036, -0.06928203230275508, 0.5]
beams:
  - {name: leg_1, nodes: [foot_1, top_1], section: tube, material: steel, elements: 8,
     up: [0.0, 1.0, 0.0]}
  - {name: leg_2, nodes: [foot_2, top_2], section: tube, material: steel, elements: 8,
     up: [-0.8660254037844387, -0.4999999999999998, 0.0]}
  - {name: leg_3, nodes: [foot_3, top_3], section: tube, material: steel, elements: 8,
     up: [0.8660254037844384, -0.5000000000000004, 0.0]}
rigid_bodies:
  - {name: platform, mass: 4, com: [0, 0, 0.5], inertia: [0.02, 0.02, 0.035],
     nodes: [centre, top_1, top_2, top_3]}
  - {name: motor_1, mass: 1.5, com: [0.3, 0.03, 0.04],
     inertia: [0.002, 0.003, 0.004, 0.0004, 0.0002, 0.0001], nodes: [foot_1]}
  - {name: motor_2, mass: 1.5, com: [-0.17598076211353308, 0.24480762113533164, 0.04],
     inertia: [0.003096410161513776, 0.0019035898384862243, 0.004, 0.00023301270189221915, -0.00018660254037844383, 0.00012320508075688776], nodes: [foot_2]}
  - {name: motor_3, mass: 1.5, com: [-0.12401923788646699, -0.2748076211353315, 0.04],
     inertia: [0.002403589838486224, 0.0025964101615137763, 0.004, -0.0006330127018922192, -1.3397459621556263e-05, -0.00022320508075688772], nodes: [foot_3]}
joints:
  - {name: hinge_1, type: revolute, nodes: [base_1, foot_1], axis: [0.0, 1.0, 0.0],
     actuation: {stiffness: 2e4}}
  - {name: hinge_2, type: revolute, nodes: [base_2, foot_2], axis: [-0.8660254037844387, -0.4999999999999998, 0.0],
     actuation: {stiffness: 2e4}}
  - {name: hinge_3, type: revolute, nodes: [base_3, foot_3], axis: [0.8660254037844384, -0.5000000000000004, 0.0],
     actuation: {stiffness: 2e4}}
supports:
  base_1: fixed
  base_2: fixed
  base_3: fixed
masses:
  top_1: {m: 0.2, J: [1e-05, 2e-05, 3e-05, 0.0, 0.0, 0.0]}
  top_2: {m: 0.2, J: [1.7500000000000002e-05, 1.2499999999999997e-05, 3e-05, 4.330127018922193e-06, 0.0, 0.0]}
  top_3: {m: 0.2, J: [1.75e-05, 1.2500000000000006e-05, 3e-05, -4.330127018922198e-06, 0.0, 0.0]}
loads:
  - name: push
    gravity: [0, 0, 0]
    forces:
      - {node: top_1, F: [10.0, 5.0, -20]}
      - {node: top_2, F: [-9.330127018922191, 6.160254037844388, -20]}
      - {node: top_3, F: [-0.6698729810778126, -11.160254037844386, -20]}
  - name: pz
    forces: [{body: platform, F: [0, 0, -100]}]
analysis:
  static: {}
  modal: {modes: 8}
  cartesian_stiffness: {body: platform}
