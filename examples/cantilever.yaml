# A steel cantilever, 1 m long, 10 mm x 10 mm square section, clamped at `root`, cut into
# 20 Euler-Bernoulli beam elements, with a 10 N downward tip load.
#
# Analytic references (E = 210 GPa, I = b h^3 / 12 = 8.3333e-10 m^4, rho A = 0.785 kg/m):
#   static tip deflection  w = F L^3 / (3 E I) = 1.9048e-2 m  (rotation F L^2 / (2 E I))
#   first bending frequency f1 = (1.8751^2 / 2 pi) sqrt(E I / (rho A L^4)) = 8.36 Hz,
#   twice (the section is square: bending about y and about z)
#   tip compliance along z C_zz = L^3 / (3 E I) = 1/525 m/N; the 6x6 Cartesian stiffness
#   K = C^-1 has K_zz = 12 E I / L^3 = 2100 N/m (the tip rotation held)
#
#   pkmfe solve examples/cantilever.yaml --out out/cantilever --vtk
pkmfe: 1
name: cantilever
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  sq10: {shape: rectangle, b: 0.010, h: 0.010}
nodes:
  root: [0, 0, 0]
  tip: [1, 0, 0]
beams:
  - {name: beam, nodes: [root, tip], section: sq10, material: steel, elements: 20}
supports:
  root: fixed
loads:
  - name: tip_load
    forces: [{node: tip, F: [0, 0, -10]}]
analysis:
  static: {loads: [tip_load]}
  modal: {modes: 6}
  cartesian_stiffness: {node: tip}
