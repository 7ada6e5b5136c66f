pkmfe: 1
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  rod: {A: 1e-4, Iy: 1e-9, Iz: 0, J: 2e-9}
nodes:
  a: [0, 0, 0]
  b: [1, 0, 0]
beams:
  - {name: beam, nodes: [a, b], section: rod, material: steel, elements: 2}
supports:
  a: fixed
loads:
  - name: tip
    forces: [{node: b, F: [0, 0, -100]}]
analysis:
  static: {loads: [tip]}
  modal: {modes: 3}
