pkmfe: 1
family: h4
parameters: {guide_mode: 1, Qz: 0.42, rod_length_12: sqrt(3) * Qz, rod_length_34: sqrt(2) * Qz}
analysis:
  modal: {modes: 1}
optimize:
  variables: {Qz: [0.35, 0.55]}
  objectives: [{maximize: workspace_volume}]
