id: syn-4115
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 990
nodes:
- {id: 0, label: ARM_B, length: 0.13731568900277205, volume: 0.09506254114549045,
  height: 0.5875251509054327}
- {id: 1, label: LEG_B, length: 0.2617238148519397, volume: 0.2226464779460171, height: 0.26902500272955554}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1373358766620592, volume: 0.25385121790651743,
  height: 0.8514724711907811}
- {id: 3, label: BODY, length: 0.06304756573670844, volume: 0.09585253456221199, height: 0.6273474178403756}
- {id: 4, label: ARM_A, length: 0.12248682834591605, volume: 0.08479262672811061,
  height: 0.5837245696400626}
- {id: 5, label: LEG_A, length: 0.2780902254006046, volume: 0.2477946017116524, height: 0.30627625401531977}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
