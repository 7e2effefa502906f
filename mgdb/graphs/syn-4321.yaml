id: syn-4321
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_B, length: 0.24917913044297996, volume: 0.2429954809554551, height: 0.25996376811594196}
- {id: 1, label: BODY, length: 0.07586670736505859, volume: 0.1535183989670755, height: 0.660218253968254}
- {id: 2, label: ARM_B, length: 0.15685616424373997, volume: 0.11207230471271788,
  height: 0.7243357487922704}
- {id: 3, label: LEG_A, length: 0.2677310452186894, volume: 0.244286636539703, height: 0.27209595959595956}
- {id: 4, label: HEAD_UPARM, length: 0.10757428889017845, volume: 0.16694641704325372,
  height: 0.8815586419753088}
- {id: 5, label: ARM_A, length: 0.14279266383935374, volume: 0.0801807617817947, height: 0.6543560606060607}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
