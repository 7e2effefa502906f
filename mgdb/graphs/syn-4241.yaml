id: syn-4241
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.17628952500372613, volume: 0.11895564140135872,
  height: 0.8205705705705706}
- {id: 1, label: HEAD, length: 0.07429872208801001, volume: 0.11176235513520713, height: 0.9253003003003003}
- {id: 2, label: LOWBODY, length: 0.09977254850737818, volume: 0.2741441321433329,
  height: 0.6423923923923923}
- {id: 3, label: BODY, length: 0.03384208618099669, volume: 0.0510190488877048, height: 0.8048048048048048}
- {id: 4, label: ARM_B, length: 0.1782666330027606, volume: 0.07393099773544691, height: 0.9196014196014196}
- {id: 5, label: LEG_A, length: 0.23514076445889595, volume: 0.184228053816438, height: 0.23986486486486483}
- {id: 6, label: LEG_B, length: 0.20238972075823247, volume: 0.18595977088051152,
  height: 0.48356464572680796}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
