# The book's case study robot (Ch.5 sec 7: a 4-dof Schoenflies PKM; geometry is pkmfe's own,
# docs/families.md) at its home pose: the platform displacement under 1000 N along x and the
# first ten frequencies, as in the chapter's Tables 1-2.
#
#   pkmfe solve examples/schonflies_home.yaml
pkmfe: 1
name: schonflies_home
family: schonflies_4leg
parameters: {arm_diameter: 0.060, arm_elements: 3}
analysis:
  formulation: exact
  static: {loads: [fx_1000N]}
  modal: {modes: 10}
  cartesian_stiffness: {body: platform}
