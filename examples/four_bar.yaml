# A planar four-bar linkage in the x-y plane with flexible aluminium links (crank, coupler,
# rocker; 10 beam elements each) and a rigid, fixed ground link carrying the two ground pivots.
# All four revolute axes are along z.
#
#   O2 (0, 0)  ground pivot of the crank      A (0, 0.1)   crank - coupler
#   O4 (0.3, 0) ground pivot of the rocker    B (0.3, 0.2) coupler - rocker
#
# With passive joints the linkage has mobility 1 (the crank angle). The drive joint at O2 is
# `locked` (a motor holding its position), so the structure has mobility 0.
# In 3D, four parallel revolute axes in a closed loop of rigid links would be overconstrained;
# here the links are flexible beams, so the loop closes elastically, and any dependent
# constraint rows that remain are detected and reported by the solver as redundant.
pkmfe: 1
name: four-bar
materials:
  aluminium: {E: 70e9, nu: 0.33, rho: 2700}
sections:
  # b along local y: in the plane of the linkage for every link (local z = global Z by default)
  link: {shape: rectangle, b: 0.020, h: 0.006}
nodes:
  ground_o2: [0, 0, 0]
  ground_o4: [0.3, 0, 0]
  crank_o2: [0, 0, 0]
  crank_a: [0, 0.1, 0]
  coupler_a: [0, 0.1, 0]
  coupler_b: [0.3, 0.2, 0]
  rocker_b: [0.3, 0.2, 0]
  rocker_o4: [0.3, 0, 0]
beams:
  - {name: crank, nodes: [crank_o2, crank_a], section: link, material: aluminium, elements: 10}
  - {name: coupler, nodes: [coupler_a, coupler_b], section: link, material: aluminium,
     elements: 10}
  - {name: rocker, nodes: [rocker_b, rocker_o4], section: link, material: aluminium,
     elements: 10}
rigid_bodies:
  - {name: ground, fixed: true, nodes: [ground_o2, ground_o4]}
joints:
  - {name: drive, type: revolute, nodes: [ground_o2, crank_o2], axis: [0, 0, 1],
     actuation: locked}
  - {name: joint_a, type: revolute, nodes: [crank_a, coupler_a], axis: [0, 0, 1]}
  - {name: joint_b, type: revolute, nodes: [coupler_b, rocker_b], axis: [0, 0, 1]}
  - {name: joint_o4, type: revolute, nodes: [rocker_o4, ground_o4], axis: [0, 0, 1]}
loads:
  - name: coupler_push
    forces: [{node: coupler_a, F: [20, -50, 0]}]
  - name: self_weight
    gravity: [0, -9.81, 0]
analysis:
  static: {}
  modal: {modes: 6}
  cartesian_stiffness: {node: coupler_b}
