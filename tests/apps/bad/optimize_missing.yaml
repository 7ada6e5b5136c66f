pkmfe: 1
parameters: {L: 1.0, d: 0.06, t: 0.002, n: 10}
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  tube: {shape: tube, d: d, t: t}
nodes:
  root: [0, 0, 0]
  tip: [L, 0, 0]
beams:
  - {name: b, nodes: [root, tip], section: tube, material: steel, elements: n}
supports:
  root: fixed
analysis:
  modal: {modes: 2}

