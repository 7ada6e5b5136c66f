# Ch.2's 6-UPS Gough-Stewart platform (Bingul & Karahan; the chapter's point tables and masses,
# tubes and actuator stiffnesses of pkmfe's own, docs/families.md) at its home pose, and a small
# grid inside its +-25 mm leg stroke.
#
#   pkmfe solve examples/stewart_6ups.yaml            # 1000 N along x, modes, stiffness, indices
#   pkmfe sweep examples/stewart_6ups.yaml --out out/stewart_sweep
pkmfe: 1
name: stewart_6ups
family: stewart_6ups
pose: {position: [0, 0, 0.25], rpy: [0, 0, 0]}
analysis:
  static: {loads: [fx_1000N]}
  modal: {modes: 6}
  cartesian_stiffness: {body: platform}
sweep: {x: [-0.01, 0.01, 0.01], y: [-0.01, 0.01, 0.01], z: [0.24, 0.26, 0.01]}
