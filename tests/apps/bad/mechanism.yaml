# A beam hinged to the ground at one end about z: free to swing (mobility 1).
pkmfe: 1
materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}
sections: {rod: {shape: circle, d: 0.02}}
nodes: {g: [0, 0, 0], a: [0, 0, 0], b: [1, 0, 0]}
beams:
  - {name: arm, nodes: [a, b], section: rod, material: steel, elements: 2}
supports: {g: fixed}
joints:
  - {name: hinge, type: revolute, nodes: [g, a], axis: [0, 0, 1]}
loads:
  - name: push
    forces: [{node: b, F: [0, 10, 0]}]
analysis:
  static: {}
