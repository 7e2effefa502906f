id: syn-4592
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_32:15'
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 15
nodes:
- {id: 0, label: LOWARM_A, length: 0.13668921535441816, volume: 0.08762002743484225,
  height: 0.5929276315789472}
- {id: 1, label: LEG_B, length: 0.22014050171040891, volume: 0.07930384087791496,
  height: 0.1287112010796221}
- {id: 2, label: BODY_LEGS, length: 0.1975892173474884, volume: 0.33076131687242805,
  height: 0.4667678812415655}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2411914918775792, volume: 0.41700960219478744,
  height: 0.8219298245614037}
- {id: 4, label: LEG_A, length: 0.20438957371010516, volume: 0.08530521262002745,
  height: 0.13466536712150748}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
