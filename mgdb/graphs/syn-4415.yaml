id: syn-4415
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2340
nodes:
- {id: 0, label: LEG_A, length: 0.26267573250359094, volume: 0.23331121433311214,
  height: 0.2638686485961331}
- {id: 1, label: BODY, length: 0.08696579913650826, volume: 0.20517584605175848, height: 0.6916381278538812}
- {id: 2, label: LEG_B, length: 0.24202213695321487, volume: 0.24658261446582616,
  height: 0.27498731608320637}
- {id: 3, label: ARM_A, length: 0.17267110225312413, volume: 0.09727936297279363,
  height: 0.8542749173358526}
- {id: 4, label: HEAD, length: 0.07883539730062547, volume: 0.10935633709356338, height: 0.9036529680365296}
- {id: 5, label: ARM_B, length: 0.1568298318529363, volume: 0.10829462508294625, height: 0.773972602739726}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
