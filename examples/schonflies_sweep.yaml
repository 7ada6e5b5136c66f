# First frequency of the Schoenflies robot over its constant-orientation workspace (Ch.5
# Fig. 13 and eq 51): a grid of 5 cm cells, platform rotation 0.
#
#   pkmfe sweep examples/schonflies_sweep.yaml --out out/sweep
pkmfe: 1
name: schonflies_sweep
family: schonflies_4leg
analysis:
  modal: {modes: 3}
sweep: {x: [-0.15, 0.15, 0.05], y: [-0.15, 0.15, 0.05], z: [-0.80, -0.60, 0.05], rotation_z: 0}
