pkmfe: 1
family: schonflies_4leg
pose: {position: [0, 0, -0.70], rotation_z: 0}
trajectory: {type: line, to: {position: [0.1, 0, -0.70]}, law: scurve, vmax: 1.0, amax: 10,
             jmax: 500}
analysis:
  transient:
    method: ida
    update_tolerance: -1.0e-5
