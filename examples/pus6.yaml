# The 6-PUS parallel manipulator with vertical sliders on the base, after Ch.18 of Serial and
# Parallel Robot Manipulators (Kucuk (ed.), InTech 2012, CC BY 3.0; Thanh, Quoc & Glazunov):
# the chapter's parametric layout (two equilateral triangles on the base and on the platform)
# with pkmfe's own dimensions (the chapter gives none; docs/families.md), steel tube links, at
# its home pose, and a small grid around it.
#
#   pkmfe solve examples/pus6.yaml
#   pkmfe sweep examples/pus6.yaml --out out/pus6_sweep
pkmfe: 1
name: pus6
family: pus6
parameters: {link_elements: 2}
pose: {position: [0, 0, 0.45]}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [-0.04, 0.04, 0.04], y: [-0.04, 0.04, 0.04], z: [0.42, 0.48, 0.03]}
