pkmfe: 1
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  rod: {shape: circle, d: 0.02}
nodes:
  hub: [0, 0, 0]
repeat:
  - name: spoke
    copies: 4
    about: {axis: [0, 0, 1]}
    nodes:
      rim: [1, 0, 0]
    beams:
      - {name: spoke, nodes: [hub, rim], section: rod, material: steel}
    supports:
      rim: [1, 0, 1, 0, 0, 0]
analysis:
  modal: {modes: 3}
