# Design study of the Schoenflies robot (Ch.5 sec 7 architecture, family schonflies_4leg): the
# largest global first frequency Omega_1 (Ch.5 eq 51) over the constant-orientation workspace of
# Ch.5 Fig. 13 against the least moving mass, with the arm and coupler lengths and tubes as the
# design variables and the worst translational stiffness k_min over the workspace kept at least
# 1.5e5 N/m (the default design's is 1.70e5 N/m) (docs/optimisation.md, Studies).
#
#   pkmfe optimize examples/optimize_schonflies.yaml --out out/opt_schonflies
#
# The workspace grid is examples/schonflies_sweep.yaml's box on a coarse 3 x 3 x 2 grid (18
# poses per design); a design that reaches none of them is infeasible.
pkmfe: 1
name: optimize_schonflies
family: schonflies_4leg
parameters:
  arm_length: 0.35        # m, first link (the family's default)
  coupler_length: 0.70    # m, parallelogram couplers
  arm_diameter: 0.060     # m, first link tube 60 x 3 mm
  arm_wall: 0.003
  coupler_diameter: 0.030 # m, coupler tubes 30 x 2 mm
  coupler_wall: 0.002
analysis:
  modal: {modes: 1}
  cartesian_stiffness: {body: platform}
sweep: {x: [-0.15, 0.15, 0.15], y: [-0.15, 0.15, 0.15], z: [-0.80, -0.60, 0.20], rotation_z: 0}
optimize:
  variables:
    arm_length: [0.30, 0.40]
    coupler_length: [0.65, 0.75]
    arm_diameter: [0.040, 0.080]
    arm_wall: [0.002, 0.005]
    coupler_diameter: [0.020, 0.040]
    coupler_wall: [0.0015, 0.003]
  objectives: [{maximize: omega_1}, {minimize: mass}]
  constraints: [{k_min: ">= 1.5e5"}]
  algorithm: {name: nsga2, population: 16, generations: 10, seed: 1}
