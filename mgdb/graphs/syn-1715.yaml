id: syn-1715
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02708937807586843, volume: 0.0007751186900494138,
  height: 0.6648648648648648}
- {id: 1, label: ARM_B, length: 0.17617527466536845, volume: 0.10183121790524173,
  height: 0.7912395153774465}
- {id: 2, label: HEAD, length: 0.09114062386850287, volume: 0.14310628815037302, height: 0.8910969793322733}
- {id: 3, label: LEG_B, length: 0.23003344730289613, volume: 0.20879759713206084,
  height: 0.2837837837837838}
- {id: 4, label: BODY, length: 0.0830973754445166, volume: 0.1928107741497917, height: 0.663063063063063}
- {id: 5, label: ARM_A, length: 0.15140757881197892, volume: 0.09776184478248232,
  height: 0.777027027027027}
- {id: 6, label: LEG_A, length: 0.24105632183086856, volume: 0.25491715919000096,
  height: 0.29299754299754305}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
