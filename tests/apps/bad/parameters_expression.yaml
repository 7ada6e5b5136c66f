# Bad input for the CLI tests: a parameter's expression with a syntax error (its own line).
pkmfe: 1
name: parameters-expression
parameters:
  L: 1
  b: 0.01
  h: b*2+
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  sq: {shape: rectangle, b: b, h: h}
nodes:
  root: [0, 0, 0]
  tip: [L, 0, 0]
beams:
  - {name: beam, nodes: [root, tip], section: sq, material: steel, elements: 4}
supports:
  root: fixed
loads:
  - {name: tip_load, forces: [{node: tip, F: [0, 0, -10]}]}
analysis:
  static: {}
