# examples/cantilever.yaml with a modal shift of 1e4 rad^2/s^2, above the lowest eigenvalue
# (2 pi 8.355 Hz)^2 = 2756 rad^2/s^2: K - sigma M is indefinite and the modal solve fails,
# while the static and Cartesian analyses are fine.
pkmfe: 1
name: cantilever_bad_shift
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  sq10: {shape: rectangle, b: 0.010, h: 0.010}
nodes:
  root: [0, 0, 0]
  tip: [1, 0, 0]
beams:
  - {name: beam, nodes: [root, tip], section: sq10, material: steel, elements: 20}
supports:
  root: fixed
loads:
  - name: tip_load
    forces: [{node: tip, F: [0, 0, -10]}]
analysis:
  static: {loads: [tip_load]}
  modal: {modes: 6, shift: 1e4}
  cartesian_stiffness: {node: tip}
