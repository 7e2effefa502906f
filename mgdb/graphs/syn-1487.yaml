id: syn-1487
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.22566813517144654, volume: 0.23569337237157303,
  height: 0.3893459915611814}
- {id: 1, label: ARM_B, length: 0.1913034314299524, volume: 0.12829385147724248, height: 0.8998510796723753}
- {id: 2, label: BODY, length: 0.07869900911557422, volume: 0.2001597018898057, height: 0.6711342764954084}
- {id: 3, label: LEG_A, length: 0.2482381324866474, volume: 0.25485759914825656, height: 0.25071729957805905}
- {id: 4, label: HEAD, length: 0.06478786036642703, volume: 0.06561085972850678, height: 0.8724440116845181}
- {id: 5, label: ARM_A, length: 0.1913034314299524, volume: 0.11538461538461538, height: 0.9002233804914372}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
