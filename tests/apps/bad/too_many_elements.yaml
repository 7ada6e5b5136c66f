# 61 beams of 10,000 elements: more than the 600,000 beam elements of a model, refused while
# reading with the memory estimate.
pkmfe: 1
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  rod: {shape: circle, d: 0.02}
nodes:
  n0: [0, 0, 0]
  n1: [1, 0, 0]
  n2: [2, 0, 0]
  n3: [3, 0, 0]
  n4: [4, 0, 0]
  n5: [5, 0, 0]
  n6: [6, 0, 0]
  n7: [7, 0, 0]
  n8: [8, 0, 0]
  n9: [9, 0, 0]
  n10: [10, 0, 0]
  n11: [11, 0, 0]
  n12: [12, 0, 0]
  n13: [13, 0, 0]
  n14: [14, 0, 0]
  n15: [15, 0, 0]
  n16: [16, 0, 0]
  n17: [17, 0, 0]
  n18: [18, 0, 0]
  n19: [19, 0, 0]
  n20: [20, 0, 0]
  n21: [21, 0, 0]
  n22: [22, 0, 0]
  n23: [23, 0, 0]
  n24: [24, 0, 0]
  n25: [25, 0, 0]
  n26: [26, 0, 0]
  n27: [27, 0, 0]
  n28: [28, 0, 0]
  n29: [29, 0, 0]
  n30: [30, 0, 0]
  n31: [31, 0, 0]
  n32: [32, 0, 0]
  n33: [33, 0, 0]
  n34: [34, 0, 0]
  n35: [35, 0, 0]
  n36: [36, 0, 0]
  n37: [37, 0, 0]
  n38: [38, 0, 0]
  n39: [39, 0, 0]
  n40: [40, 0, 0]
  n41: [41, 0, 0]
  n42: [42, 0, 0]
  n43: [43, 0, 0]
  n44: [44, 0, 0]
  n45: [45, 0, 0]
  n46: [46, 0, 0]
  n47: [47, 0, 0]
  n48: [48, 0, 0]
  n49: [49, 0, 0]
  n50: [50, 0, 0]
  n51: [51, 0, 0]
  n52: [52, 0, 0]
  n53: [53, 0, 0]
  n54: [54, 0, 0]
  n55: [55, 0, 0]
  n56: [56, 0, 0]
  n57: [57, 0, 0]
  n58: [58, 0, 0]
  n59: [59, 0, 0]
  n60: [60, 0, 0]
  n61: [61, 0, 0]
beams:
  - {nodes: [n0, n1], section: rod, material: steel, elements: 10000}
  - {nodes: [n1, n2], section: rod, material: steel, elements: 10000}
  - {nodes: [n2, n3], section: rod, material: steel, elements: 10000}
  - {nodes: [n3, n4], section: rod, material: steel, elements: 10000}
  - {nodes: [n4, n5], section: rod, material: steel, elements: 10000}
  - {nodes: [n5, n6], section: rod, material: steel, elements: 10000}
  - {nodes: [n6, n7], section: rod, material: steel, elements: 10000}
  - {nodes: [n7, n8], section: rod, material: steel, elements: 10000}
  - {nodes: [n8, n9], section: rod, material: steel, elements: 10000}
  - {nodes: [n9, n10], section: rod, material: steel, elements: 10000}
  - {nodes: [n10, n11], section: rod, material: steel, elements: 10000}
  - {nodes: [n11, n12], section: rod, material: steel, elements: 10000}
  - {nodes: [n12, n13], section: rod, material: steel, elements: 10000}
  - {nodes: [n13, n14], section: rod, material: steel, elements: 10000}
  - {nodes: [n14, n15], section: rod, material: steel, elements: 10000}
  - {nodes: [n15, n16], section: rod, material: steel, elements: 10000}
  - {nodes: [n16, n17], section: rod, material: steel, elements: 10000}
  - {nodes: [n17, n18], section: rod, material: steel, elements: 10000}
  - {nodes: [n18, n19], section: rod, material: steel, elements: 10000}
  - {nodes: [n19, n20], section: rod, material: steel, elements: 10000}
  - {nodes: [n20, n21], section: rod, material: steel, elements: 10000}
  - {nodes: [n21, n22], section: rod, material: steel, elements: 10000}
  - {nodes: [n22, n23], section: rod, material: steel, elements: 10000}
  - {nodes: [n23, n24], section: rod, material: steel, elements: 10000}
  - {nodes: [n24, n25], section: rod, material: steel, elements: 10000}
  - {nodes: [n25, n26], section: rod, material: steel, elements: 10000}
  - {nodes: [n26, n27], section: rod, material: steel, elements: 10000}
  - {nodes: [n27, n28], section: rod, material: steel, elements: 10000}
  - {nodes: [n28, n29], section: rod, material: steel, elements: 10000}
  - {nodes: [n29, n30], section: rod, material: steel, elements: 10000}
  - {nodes: [n30, n31], section: rod, material: steel, elements: 10000}
  - {nodes: [n31, n32], section: rod, material: steel, elements: 10000}
  - {nodes: [n32, n33], section: rod, material: steel, elements: 10000}
  - {nodes: [n33, n34], section: rod, material: steel, elements: 10000}
  - {nodes: [n34, n35], section: rod, material: steel, elements: 10000}
  - {nodes: [n35, n36], section: rod, material: steel, elements: 10000}
  - {nodes: [n36, n37], section: rod, material: steel, elements: 10000}
  - {nodes: [n37, n38], section: rod, material: steel, elements: 10000}
  - {nodes: [n38, n39], section: rod, material: steel, elements: 10000}
  - {nodes: [n39, n40], section: rod, material: steel, elements: 10000}
  - {nodes: [n40, n41], section: rod, material: steel, elements: 10000}
  - {nodes: [n41, n42], section: rod, material: steel, elements: 10000}
  - {nodes: [n42, n43], section: rod, material: steel, elements: 10000}
  - {nodes: [n43, n44], section: rod, material: steel, elements: 10000}
  - {nodes: [n44, n45], section: rod, material: steel, elements: 10000}
  - {nodes: [n45, n46], section: rod, material: steel, elements: 10000}
  - {nodes: [n46, n47], section: rod, material: steel, elements: 10000}
  - {nodes: [n47, n48], section: rod, material: steel, elements: 10000}
  - {nodes: [n48, n49], section: rod, material: steel, elements: 10000}
  - {nodes: [n49, n50], section: rod, material: steel, elements: 10000}
  - {nodes: [n50, n51], section: rod, material: steel, elements: 10000}
  - {nodes: [n51, n52], section: rod, material: steel, elements: 10000}
  - {nodes: [n52, n53], section: rod, material: steel, elements: 10000}
  - {nodes: [n53, n54], section: rod, material: steel, elements: 10000}
  - {nodes: [n54, n55], section: rod, material: steel, elements: 10000}
  - {nodes: [n55, n56], section: rod, material: steel, elements: 10000}
  - {nodes: [n56, n57], section: rod, material: steel, elements: 10000}
  - {nodes: [n57, n58], section: rod, material: steel, elements: 10000}
  - {nodes: [n58, n59], section: rod, material: steel, elements: 10000}
  - {nodes: [n59, n60], section: rod, material: steel, elements: 10000}
  - {nodes: [n60, n61], section: rod, material: steel, elements: 10000}
supports:
  n0: fixed
