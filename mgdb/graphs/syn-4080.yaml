id: syn-4080
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_A, length: 0.17742058364969734, volume: 0.12136247820839478,
  height: 0.7014814814814815}
- {id: 1, label: LEG_B, length: 0.2927161953764128, volume: 0.2297170443878235, height: 0.26101010101010097}
- {id: 2, label: BODY_ARM, length: 0.0926934041041547, volume: 0.2087971033927853,
  height: 0.6533333333333334}
- {id: 3, label: HEAD_UPARM, length: 0.1225887168956421, volume: 0.18868177551294085,
  height: 0.879766081871345}
- {id: 4, label: LEG_A, length: 0.314581099974093, volume: 0.25144159849805553, height: 0.2632850241545892}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
