id: syn-3787
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1140
nodes:
- {id: 0, label: ARM_A, length: 0.14868690863531664, volume: 0.09882897953931283,
  height: 0.6683333333333331}
- {id: 1, label: HEAD_UPARM, length: 0.09247507542196942, volume: 0.16497233303307168,
  height: 0.8933333333333334}
- {id: 2, label: LOWBODY, length: 0.08238717371897826, volume: 0.1558357997683696,
  height: 0.6533333333333333}
- {id: 3, label: BODY, length: 0.018422644920691577, volume: 0.01994595290181444,
  height: 0.7666666666666666}
- {id: 4, label: LEG_A, length: 0.28225365251302703, volume: 0.22378072320164716,
  height: 0.2508333333333333}
- {id: 5, label: ARM_B, length: 0.11500244495275652, volume: 0.10410500579076053,
  height: 0.6501960784313724}
- {id: 6, label: LEG_B, length: 0.26077209983726063, volume: 0.2325312057650238, height: 0.2687407407407406}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
