id: syn-4529
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.17953203714988045, volume: 0.10705462530881141,
  height: 0.7851307189542482}
- {id: 1, label: BODY_LEGS, length: 0.12269313495611354, volume: 0.2928904748833379,
  height: 0.625}
- {id: 2, label: BODY, length: 0.016200193168932335, volume: 0.01463994876017934,
  height: 0.7777777777777778}
- {id: 3, label: HEAD, length: 0.08202007908075394, volume: 0.12032207887272393, height: 0.8970588235294117}
- {id: 4, label: LEG_B, length: 0.19947916548228437, volume: 0.19233232683685603,
  height: 0.24279123414071513}
- {id: 5, label: ARM_A, length: 0.17324128885031487, volume: 0.10000914996797511,
  height: 0.9089366515837105}
- {id: 6, label: LEG_A, length: 0.22683410131172052, volume: 0.1727513953701162, height: 0.25014005602240896}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
