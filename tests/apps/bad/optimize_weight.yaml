pkmfe: 1
family: h4
variables: {w_d: 0.5}
parameters: {guide_mode: 1, Qz: 0.42, rod_length_12: sqrt(3) * Qz, rod_length_34: sqrt(2) * Qz}
analysis:
  modal: {modes: 1}
sweep: {x: [0, 0, 0.1], y: [0, 0, 0.1], z: [-0.5, -0.3, 0.1], rotation_z: 0}
optimize:
  variables: {Qz: [0.35, 0.55]}
  objectives: [{maximize: {gdi: w_dd, reachable_fraction: 0.5}}]
