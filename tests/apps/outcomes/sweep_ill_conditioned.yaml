# A Schoenflies sweep with every link cut into 300 elements: at each pose the Cartesian stiffness
# is ill-conditioned (estimated solve error ~1e-5 > 1e-6), so every reachable pose fails: the
# files are written and the sweep exits 1 (these poses used to be reported singular, f1 = 0).
pkmfe: 1
name: sweep_ill_conditioned
family: schonflies_4leg
parameters: {arm_elements: 300, coupler_elements: 300, link2_elements: 300}
analysis:
  modal: {modes: 3}
sweep: {x: [0, 0.05, 0.05], y: [0, 0, 0.05], z: [-0.70, -0.70, 0.05], rotation_z: 0}
