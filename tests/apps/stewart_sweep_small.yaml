# A small Stewart (6-UPS) workspace map for the kinematic-index checks (check_kinematics.py):
# 3 x 3 positions at the home height, identity orientation, 2 modes.
pkmfe: 1
name: stewart_small
family: stewart_6ups
analysis:
  modal: {modes: 2}
sweep: {x: [-0.02, 0.02, 0.02], y: [-0.02, 0.02, 0.02], z: [0.25, 0.25, 0.01]}
