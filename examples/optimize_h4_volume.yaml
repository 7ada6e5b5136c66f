# The largest workspace of the H4 of Ch.20 of Serial and Parallel Robot Manipulators (ed. S.
# Kucuk, InTech 2012; Falahian, Daniali & Varedi, sec 4.5.1, Table 1): the workspace volume
# (the measure of the reachable part of the grid below, m^3 rad) over the chapter's design
# variables d, h and Qz in its bounds (d/dq, h/dq in [0.01, 0.15], Qz/dq in [0.35, 0.55] with
# the actuator range dq = 1 m), subject to its dexterity condition 1/kappa > 0.01 (here over
# every reachable pose of the grid), by a genetic algorithm (docs/optimisation.md, Studies).
#
#   pkmfe optimize examples/optimize_h4_volume.yaml --out out/opt_h4_volume
#
# The guides follow the design as eq 25 places them (guide_mode: 1) and the rods follow Qz
# (M1 = M2 = sqrt(3) Qz, M3 = M4 = sqrt(2) Qz), so every design has q = 0 at its home pose. The
# grid holds the reach of every design of the bounds: x, y in [-0.3, 0.3] m, z over the
# actuators' range below the base, the rotation in [-0.4, 0.4] rad (3430 poses).
pkmfe: 1
name: optimize_h4_volume
family: h4
parameters:
  guide_mode: 1                 # guides at eq 25's A_i of the current h, d, Qz
  d: 0.06                       # m, ball joint from the lateral revolute (eq 25)
  h: 0.06                       # m, lateral revolute from B (eq 25)
  Qz: 0.42                      # m, depth of B at home (eq 25)
  rod_length_12: sqrt(3) * Qz   # m, M1 = M2 (eq 25)
  rod_length_34: sqrt(2) * Qz   # m, M3 = M4 (eq 25)
  stroke_min: -0.5              # m, actuator range dq = 1 m
  stroke_max: 0.5
analysis:
  modal: {modes: 1}
sweep: {x: [-0.3, 0.3, 0.1], y: [-0.3, 0.3, 0.1], z: [-1.1, 0.2, 0.1],
        rotation_z: [-0.4, -0.2, 0, 0.2, 0.4]}
optimize:
  variables: {d: [0.01, 0.15], h: [0.01, 0.15], Qz: [0.35, 0.55]}
  objectives: [{maximize: workspace_volume}]
  constraints: [{inverse_condition: ">= 0.01"}]
  algorithm: {name: sga, population: 8, generations: 4, seed: 1}
