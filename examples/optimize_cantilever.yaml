# Minimum-mass steel tube cantilever (1 m, wall 2 mm) whose first natural frequency is at least
# 50 Hz: the outer diameter d is the design variable (docs/optimisation.md).
#
#   pkmfe optimize examples/optimize_cantilever.yaml --out out/opt
#
# Closed form (Euler-Bernoulli): f1 = (beta1^2 / (2 pi L^2)) sqrt(E I / (rho A)) with
# beta1 = 1.8751 and, for a tube, I / A = (d^2 + (d - 2t)^2) / 16. Mass and f1 both grow with d,
# so the optimum is the d where f1 = 50 Hz: d* = t + sqrt(8 c^2 - t^2) with
# c = 2 pi L^2 f_min / (beta1^2 sqrt(E / rho)), here d* = 50.82 mm (mass 2.407 kg).
pkmfe: 1
name: optimize-cantilever
parameters:
  L: 1.0        # m, length
  d: 0.060      # m, outer diameter (the design variable)
  t: 0.002      # m, wall thickness
  n: 20         # elements
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  tube: {shape: tube, d: d, t: t}
nodes:
  root: [0, 0, 0]
  tip: [L, 0, 0]
beams:
  - {name: beam, nodes: [root, tip], section: tube, material: steel, elements: n}
supports:
  root: fixed
analysis:
  modal: {modes: 2}
optimize:
  variables: {d: [0.02, 0.10]}
  objectives: [{minimize: mass}]
  constraints: [{f1: ">= 50"}]
  algorithm: {name: pso, population: 16, generations: 30, seed: 1}
