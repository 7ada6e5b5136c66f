# A Delta platform cannot turn: a pose with a rotation is unreachable (exit 2).
pkmfe: 1
family: delta
pose: {position: [0, 0, -0.8], rotation_z: 0.1}
analysis: {static: {}}
