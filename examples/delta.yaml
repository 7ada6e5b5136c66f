# The Delta robot (Clavel's 3-R(SS)2; geometry, tubes and masses of a pick-and-place design of
# pkmfe's own, docs/families.md) at its home pose, and a small grid of its workspace.
#
#   pkmfe solve examples/delta.yaml            # home pose: 1000 N along x, modes, stiffness
#   pkmfe sweep examples/delta.yaml --out out/delta_sweep
pkmfe: 1
name: delta
family: delta
parameters: {arm_elements: 3, rod_elements: 2}
pose: {position: [0, 0, -0.80]}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [-0.2, 0.2, 0.1], y: [-0.2, 0.2, 0.1], z: [-0.9, -0.7, 0.1]}
