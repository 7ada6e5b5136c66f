pkmfe: 1
materials:
  steel: {E: [210e9], nu: 0.3, rho: 7850}
sections:
  rod: {shape: circle, d: 0.02}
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
