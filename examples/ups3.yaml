# Ch.3's non-redundant 3-legged 6-dof UPS manipulator (Abedinnasab, Yoon & Zohoor; g = 1 m,
# h = 0.5 m; tubes, masses and actuator stiffnesses of pkmfe's own, docs/families.md) at a pose
# of the plane z = 0.75 m of the chapter's Figs 7-10, and a small grid around it.
#
#   pkmfe solve examples/ups3.yaml            # 1000 N along x, modes, stiffness, indices
#   pkmfe sweep examples/ups3.yaml --out out/ups3_sweep
pkmfe: 1
name: ups3
family: ups3
parameters: {lower_elements: 2, upper_elements: 1}
pose: {position: [0.1, -0.05, 0.75], rpy: [0.05, -0.03, 0.1]}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [-0.2, 0.2, 0.1], y: [-0.2, 0.2, 0.1], z: [0.65, 0.85, 0.1]}
