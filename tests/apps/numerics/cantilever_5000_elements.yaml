# The 1 m cantilever of examples/cantilever.yaml cut into 5000 elements: K is too
# ill-conditioned for its results (tip deflection 2.7 % off): pkmfe refuses them (exit 1).
pkmfe: 1
name: cantilever
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  sq10: {shape: rectangle, b: 0.010, h: 0.010}
nodes:
  root: [0, 0, 0]
  tip: [1, 0, 0]
beams:
  - {name: beam, nodes: [root, tip], section: sq10, material: steel, elements: 5000}
supports:
  root: fixed
loads:
  - name: tip_load
    forces: [{node: tip, F: [0, 0, -10]}]
analysis:
  static: {loads: [tip_load]}
  modal: {modes: 6}
  cartesian_stiffness: {node: tip}
