# The steel cantilever of cantilever.yaml written with parameters: every number below is an
# expression over the `parameters` block (docs/model-format.md "Parameters and expressions").
# With the values given here the file is the same model as cantilever.yaml (1 m, 10 mm x 10 mm,
# 20 elements, 10 N at the tip), so w = F L^3 / (3 E I) = 1.9048e-2 m.
#
# Override any parameter from the command line; VALUE may be an expression too:
#   pkmfe solve examples/param_cantilever.yaml --set L=2          # w x 8 (w ~ L^3)
#   pkmfe solve examples/param_cantilever.yaml --set h=2*b        # I x 8 (bending about y)
pkmfe: 1
name: param-cantilever
parameters:
  L: 1                 # m, length
  b: 0.010             # m, section width
  h: b                 # m, section height (square by default)
  n: 20                # elements (an integer: an expression here must evaluate to one)
  F: 10                # N, tip load (downwards)
  E: 210e9             # Pa
materials:
  steel: {E: E, nu: 0.3, rho: 7850}
sections:
  sq: {shape: rectangle, b: b, h: h}
nodes:
  root: [0, 0, 0]
  tip: [L, 0, 0]
beams:
  - {name: beam, nodes: [root, tip], section: sq, material: steel, elements: n}
supports:
  root: fixed
loads:
  - name: tip_load
    forces: [{node: tip, F: [0, 0, -F]}]
analysis:
  static: {loads: [tip_load]}
  modal: {modes: 6}
  cartesian_stiffness: {node: tip}
