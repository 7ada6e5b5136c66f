pkmfe: 1
materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}
sections: {rod: {shape: circle, d: 0.02}}
nodes: {a: [0, 0, 0], b: [1, 0, 0], c: [1, 0, 0], d: [2, 0, 0], e: [1.5, 0, 0]}
beams:
  - {name: l, nodes: [a, b], section: rod, material: steel}
  - {name: r, nodes: [c, d], section: rod, material: steel}
supports: {a: fixed, d: fixed}
joints:
  - {name: hinge, type: revolute, nodes: [b, c], axis: [0, 0, 0]}
