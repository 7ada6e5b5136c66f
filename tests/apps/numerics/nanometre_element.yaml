# A 1e-9 m beam next to a 1 m one: an input error naming the beam (exit 2), not a mechanism.
pkmfe: 1
name: nanometre_element
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  sq10: {shape: rectangle, b: 0.010, h: 0.010}
nodes:
  root: [0, 0, 0]
  mid: [1, 0, 0]
  stub: [1.000000001, 0, 0]
beams:
  - {name: arm, nodes: [root, mid], section: sq10, material: steel, elements: 4}
  - {name: stub, nodes: [mid, stub], section: sq10, material: steel}
supports:
  root: fixed
loads:
  - name: tip_load
    forces: [{node: stub, F: [0, 0, -10]}]
analysis:
  static: {loads: [tip_load]}
