# The butterfly path of Ch.1 eqs 57-58 (Kucuk, Serial and Parallel Robot Manipulators, InTech
# 2012, CC BY 3.0): P = (15, 15) + 0.5 (cos 0.4 pi t, sin 0.8 pi t) over 5 s at phi = 30 deg,
# in Table 1's units read as 0.1 m, run rest to rest with Kane's transition law (the chapter's
# constant parameter speed starts with a velocity jump). The manipulator works in a horizontal
# plane: gravity acts out of the plane, on the links' bending.
#
#   pkmfe simulate examples/rrr3_planar_butterfly.yaml --out out/butterfly
pkmfe: 1
name: rrr3_planar_butterfly
family: rrr3_planar
pose: {position: [1.55, 1.5, 0], rotation_z: 0.5235987755982988}
trajectory: {type: butterfly, size: 0.05, law: kane, duration: 5.0}
analysis:
  transient:
    method: ida
    dt_out: 1.0e-2
    update_interval: 2.0e-2
    damping: {rayleigh: [2.0, 1.0e-4]}
    gravity: [0, 0, -9.81]
    settle_window: 0.2
    settle_tolerance: 1.0e-5
