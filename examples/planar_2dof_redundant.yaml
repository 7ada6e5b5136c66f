# Ch.12's 2-dof planar PKM with three actuated 2R chains (Shang & Cong; base points A1 (0, 0.25),
# A2 (0.433, 0), A3 (0.433, 0.5) m, links 0.244 m; aluminium bars, end-effector and servo
# stiffness of pkmfe's own, docs/families.md) at the start of the chapter's straight line
# (0.22, 0.29) m, and a grid over the square holding the chapter's trajectories.
#
#   pkmfe solve examples/planar_2dof_redundant.yaml
#   pkmfe sweep examples/planar_2dof_redundant.yaml --out out/planar_2dof_redundant_sweep
pkmfe: 1
name: planar_2dof_redundant
family: planar_2dof_redundant
parameters: {link_elements: 2}
pose: {position: [0.22, 0.29, 0]}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [0.21, 0.37, 0.02], y: [0.17, 0.33, 0.02], z: [0, 0, 1]}
