id: syn-4672
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.17537682710075103, volume: 0.12355691947976036,
  height: 0.6601333333333333}
- {id: 1, label: LEG_B, length: 0.23974695082649036, volume: 0.23834575478591266,
  height: 0.30666666666666675}
- {id: 2, label: HEAD_UPARM, length: 0.11138749519252655, volume: 0.17908811924594478,
  height: 0.8923529411764703}
- {id: 3, label: BODY, length: 0.0862430013579977, volume: 0.13407862048809002, height: 0.6673333333333332}
- {id: 4, label: LEG_A, length: 0.2606821273644719, volume: 0.22658190851965515, height: 0.2683687943262411}
- {id: 5, label: ARM_A, length: 0.12656359815776255, volume: 0.09834867748063716,
  height: 0.6951666666666668}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
