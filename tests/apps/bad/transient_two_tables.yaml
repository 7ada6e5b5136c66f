# Two load histories from two tables of the same name in different folders, the second with a
# bad row: the error names and quotes the second table, with its own line.
pkmfe: 1
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  rod: {shape: circle, d: 0.02}
nodes:
  a: [0, 0, 0]
  b: [1, 0, 0]
beams:
  - {name: beam, nodes: [a, b], section: rod, material: steel, elements: 2}
supports:
  a: fixed
loads:
  - name: tip
    forces: [{node: b, F: [0, 0, -100]}]
  - name: side
    forces: [{node: b, F: [0, 100, 0]}]
analysis:
  transient:
    t_end: 0.5
    loads:
      - {load: tip, history: {table: two_tables/good/t.csv}}
      - {load: side, history: {table: two_tables/bad/t.csv}}
