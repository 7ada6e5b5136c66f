# Two cantilevers clamped at their outer ends `a` and `b`, meeting at mid-span, where a
# spherical joint (a pin: translations shared, rotations free) connects their tips p1 and p2.
# Coincident nodes are distinct unless a joint joins them.
#
# Under a vertical load at the pin each cantilever carries half of it:
#   w = (F/2) L^3 / (3 E I) with L = 0.5 m.
pkmfe: 1
name: two-cantilevers-pinned
materials:
  steel: {E: 210e9, G: 80.77e9, rho: 7850}
sections:
  sq10: {A: 1.0e-4, Iy: 8.3333e-10, Iz: 8.3333e-10, J: 1.406e-9}
nodes:
  a: [0, 0, 0]
  p1: [0.5, 0, 0]
  p2: [0.5, 0, 0]
  b: [1, 0, 0]
beams:
  - {name: left, nodes: [a, p1], section: sq10, material: steel, elements: 10, up: [0, 0, 1]}
  - {name: right, nodes: [p2, b], section: sq10, material: steel, elements: 10}
joints:
  - {name: pin, type: spherical, nodes: [p1, p2]}
supports:
  a: fixed
  b: fixed
loads:
  - name: tip
    forces: [{node: p1, F: [0, 0, -1.0], M: [0, 0, 0]}]
analysis:
  formulation: exact
  mass: consistent
  beam: euler-bernoulli
  static: {loads: [tip]}
  modal: {modes: 6}
  cartesian_stiffness: {node: p1}
