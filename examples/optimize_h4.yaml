# The design study of Ch.20 of Serial and Parallel Robot Manipulators (ed. S. Kucuk, InTech 2012;
# Falahian, Daniali & Varedi, sec 4.5.2) on the h4 family: the largest global dexterity index
# GDI = (1/V) integral 1/kappa dV over the workspace, with the chapter's design variables d, h and
# Qz in the chapter's bounds (d/dq, h/dq in [0.01, 0.15], Qz/dq in [0.35, 0.55] with the actuator
# range dq = 1 m, which the chapter's Tables 1-3 imply) and its dexterity constraint
# 1/kappa > 0.01, here over every pose of the grid, by a genetic algorithm (docs/optimisation.md,
# Studies).
#
#   pkmfe optimize examples/optimize_h4.yaml --out out/opt_h4
#
# The rods follow Qz as in eq 25 (M1 = M2 = sqrt(3) Qz, M3 = M4 = sqrt(2) Qz); the guides stay
# at the family's eq 25 points (guide_mode 0; examples/optimize_h4_volume.yaml and
# optimize_h4_mixed.yaml let them follow the design). The workspace is a grid of positions and platform rotations
# (81 poses); a design that reaches none of them is infeasible.
pkmfe: 1
name: optimize_h4
family: h4
parameters:
  d: 0.06                       # m, ball joint from the lateral revolute (eq 25)
  h: 0.06                       # m, lateral revolute from B (eq 25)
  Qz: 0.42                      # m, depth of B at home (eq 25)
  rod_length_12: sqrt(3) * Qz   # m, M1 = M2 (eq 25)
  rod_length_34: sqrt(2) * Qz   # m, M3 = M4 (eq 25)
  stroke_min: -0.5              # m, actuator range dq = 1 m
  stroke_max: 0.5
analysis:
  modal: {modes: 1}
sweep: {x: [-0.10, 0.10, 0.10], y: [-0.10, 0.10, 0.10], z: [-0.50, -0.30, 0.10],
        rotation_z: [-0.3, 0, 0.3]}
optimize:
  variables: {d: [0.01, 0.15], h: [0.01, 0.15], Qz: [0.35, 0.55]}
  objectives: [{maximize: gdi}]
  constraints: [{inverse_condition: ">= 0.01"}]
  algorithm: {name: sga, population: 16, generations: 10, seed: 1}
