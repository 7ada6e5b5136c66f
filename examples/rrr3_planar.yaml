# The planar 3-RRR of Ch.1 (Kucuk) of Serial and Parallel Robot Manipulators (InTech 2012,
# CC BY 3.0) with the data of its Table 1 (length unit read as 0.1 m; steel tube links of
# Table 1's 10 kg; docs/families.md) at the centre of the chapter's butterfly path, and a small
# grid around it.
#
#   pkmfe solve examples/rrr3_planar.yaml
#   pkmfe sweep examples/rrr3_planar.yaml --out out/rrr3_sweep
pkmfe: 1
name: rrr3_planar
family: rrr3_planar
parameters: {branch1: 1, branch2: 1, branch3: 1, link_elements: 2}
pose: {position: [1.5, 1.5, 0], rotation_z: 0.5235987755982988}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [1.4, 1.6, 0.05], y: [1.4, 1.6, 0.05], rotation_z: [0.4, 0.5235987755982988, 0.65]}
