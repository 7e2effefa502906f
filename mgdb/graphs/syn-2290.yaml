id: syn-2290
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.29013402247495484, volume: 0.20329257462941455,
  height: 0.7437037037037036}
- {id: 1, label: LEG_B, length: 0.22251931956450194, volume: 0.24892410683789876,
  height: 0.28135964912280703}
- {id: 2, label: LOWBODY, length: 0.06464278435531645, volume: 0.07111141471411982,
  height: 0.5631944444444444}
- {id: 3, label: BODY, length: 0.04853931020006962, volume: 0.03149122207801079, height: 0.8399999999999999}
- {id: 4, label: LOWBODY, length: 0.07036712897899673, volume: 0.08716442379943985,
  height: 0.6255952380952381}
- {id: 5, label: HEAD, length: 0.046652670848305815, volume: 0.09727440398934352,
  height: 0.9249999999999999}
- {id: 6, label: LOWBODY, length: 0.03150287780715781, volume: 0.018170640071043104,
  height: 0.8055555555555557}
- {id: 7, label: LEG_A, length: 0.22564188577069677, volume: 0.24257121388072955,
  height: 0.27815315315315314}
edges:
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
