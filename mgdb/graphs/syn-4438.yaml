id: syn-4438
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_32:30'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_A, length: 0.1365519118022505, volume: 0.10017271157167529, height: 0.6194805194805194}
- {id: 1, label: LEG_B, length: 0.3120840176606423, volume: 0.22834937083641743, height: 0.2681277056277056}
- {id: 2, label: BODY, length: 0.05000074400056998, volume: 0.07216876387860843, height: 0.6168831168831168}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.185318829417308, volume: 0.34739698988403644,
  height: 0.8311688311688311}
- {id: 4, label: LEG_A, length: 0.3160444971192293, volume: 0.25191216382926224, height: 0.27484760137821357}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
