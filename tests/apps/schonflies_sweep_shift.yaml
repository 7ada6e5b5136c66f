# The Schoenflies robot at home, solved and swept (one pose: home) with a modal shift other
# than the default: `pkmfe sweep` must use analysis.modal.shift as `pkmfe solve` does
# (check_sweep_shift.py compares the two; schonflies_sweep_shift_high.yaml is the same with a
# shift above the lowest eigenvalue, which both refuse).
pkmfe: 1
name: schonflies_sweep_shift
family: schonflies_4leg
analysis:
  modal: {modes: 4, shift: 5000}
sweep: {x: [0, 0, 0.05], y: [0, 0, 0.05], z: [-0.70, -0.70, 0.05], rotation_z: 0}
