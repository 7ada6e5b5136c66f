# schonflies_sweep_shift.yaml with a shift (1e6 rad^2/s^2, f = 159 Hz) above the lowest
# eigenvalue (f1 = 21 Hz): K - sigma M is not positive definite, so the sweep's pose fails
# with that message (an ignored shift would give a valid map).
pkmfe: 1
name: schonflies_sweep_shift_high
family: schonflies_4leg
analysis:
  modal: {modes: 4, shift: 1.0e6}
sweep: {x: [0, 0, 0.05], y: [0, 0, 0.05], z: [-0.70, -0.70, 0.05], rotation_z: 0}
