# A portal frame in the x-z plane: two 3 m columns clamped at their feet and a 4 m girder,
# rigidly connected at the corners (beams sharing a node are rigidly connected). Steel HEA 200
# section (A, Iy strong axis, Iz weak axis, J from section tables); strong axis in the plane of
# the frame for all three members (columns: local z = global X by default for vertical beams;
# girder: `up: [0, 0, 1]`).
#
# Load cases: a 10 kN horizontal sway load at the top-left corner, and self weight.
pkmfe: 1
name: portal-frame
materials:
  steel: {E: 210e9, G: 80.77e9, rho: 7850}
sections:
  hea200: {A: 53.8e-4, Iy: 36.92e-6, Iz: 13.36e-6, J: 0.21e-6}
nodes:
  foot_left: [0, 0, 0]
  foot_right: [4, 0, 0]
  top_left: [0, 0, 3]
  top_right: [4, 0, 3]
beams:
  - {name: column_left, nodes: [foot_left, top_left], section: hea200, material: steel,
     elements: 6}
  - {name: column_right, nodes: [foot_right, top_right], section: hea200, material: steel,
     elements: 6}
  - {name: girder, nodes: [top_left, top_right], section: hea200, material: steel,
     elements: 8, up: [0, 0, 1]}
supports:
  foot_left: fixed
  foot_right: fixed
loads:
  - name: sway
    forces: [{node: top_left, F: [10.0e3, 0, 0]}]
  - name: self_weight
    gravity: [0, 0, -9.81]
analysis:
  static: {loads: [sway, self_weight]}
  modal: {modes: 6}
  cartesian_stiffness: {node: top_left}
