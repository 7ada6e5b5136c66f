# A family file at a pose without an analysis block, a sweep or a trajectory: nothing to solve.
pkmfe: 1
name: fam_noan
family: schonflies_4leg
pose: {position: [0, 0, -0.7], rotation_z: 0}
