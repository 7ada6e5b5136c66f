# The mixed performance index of the H4 of Ch.20 of Serial and Parallel Robot Manipulators (ed.
# S. Kucuk, InTech 2012; Falahian, Daniali & Varedi, sec 4.3 eq 36 and sec 4.5.3, Table 3):
#   eta = w_d GDI + (1 - w_d) V / V*,
# GDI the mean 1/kappa over the workspace, V the workspace volume and V* "the robot size", the
# area of the fixed platform times the largest reach of the end effector along z: here the area
# of the guides' quadrilateral A_1 A_2 A_3 A_4 of eq 25 times the actuators' range dq (the
# reach along z of every design, whose carriages all move with z at the centre of the grid).
# Same variables, bounds, constraint and grid as examples/optimize_h4_volume.yaml (Table 1).
#
#   pkmfe optimize examples/optimize_h4_mixed.yaml --out out/opt_h4_mixed               # w_d = 0.5
#   pkmfe optimize examples/optimize_h4_mixed.yaml --out out/opt_h4_mixed_25 --set w_d=0.25
#
# The weights are parameters of the file, so V* follows each design (docs/optimisation.md,
# "The block": a weighted sum).
pkmfe: 1
name: optimize_h4_mixed
family: h4
variables:
  w_d: 0.5                      # the weight of GDI in eq 36
  # V* (m^3): the area of the guides at q = 0, (-h-Qz, -d-Qz), (-h-Qz, d+Qz), (h, d+Qz),
  # (h+Qz, -d) (shoelace formula), times dq = stroke_max - stroke_min
  V_star: (5*(h + Qz)*(d + Qz) + h*(d + Qz) + h*d + d*(h + Qz)) / 2 * (stroke_max - stroke_min)
  w_v: (1 - w_d) / V_star       # 1/m^3, the weight of V (m^3 rad) in eq 36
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
  objectives: [{maximize: {gdi: w_d, workspace_volume: w_v}}]
  constraints: [{inverse_condition: ">= 0.01"}]
  algorithm: {name: sga, population: 8, generations: 4, seed: 1}
