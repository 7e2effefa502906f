id: syn-3859
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 540
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16536349609278633, volume: 0.42405148143182736,
  height: 0.6323191733639496}
- {id: 1, label: LEG_B, length: 0.1845025217203246, volume: 0.12763104973857087, height: 0.23041044776119404}
- {id: 2, label: LEG_A, length: 0.18285741342852788, volume: 0.12508379139294812,
  height: 0.2333333333333334}
- {id: 3, label: ARM_A, length: 0.19585735886327862, volume: 0.1079233141171739, height: 0.7197632527020073}
- {id: 4, label: ARM_B, length: 0.1790106005065095, volume: 0.10524198954283417, height: 0.7811833688699361}
- {id: 5, label: HEAD, length: 0.09240860938857316, volume: 0.11006837377664568, height: 0.9067164179104479}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
