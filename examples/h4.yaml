# The H4 robot of Ch.20 (Falahian, Daniali & Varedi) of Serial and Parallel Robot Manipulators
# (InTech 2012, CC BY 3.0) with the data of its eq 25 (h = d = 6 cm, Qz = 42 cm; tubes, masses
# and actuators of pkmfe's own, docs/families.md) at the chapter's example pose of eq 26
# (x = 5 cm, y = -5 cm, z = -30 cm, theta = pi/6), and a small grid of its workspace.
#
#   pkmfe solve examples/h4.yaml
#   pkmfe sweep examples/h4.yaml --out out/h4_sweep
pkmfe: 1
name: h4
family: h4
pose: {position: [0.05, -0.05, -0.30], rotation_z: 0.5235987755982988}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [-0.05, 0.05, 0.05], y: [-0.05, 0.05, 0.05], z: [-0.45, -0.35, 0.05],
        rotation_z: [-0.3, 0, 0.3]}
