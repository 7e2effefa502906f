id: syn-4457
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 270
nodes:
- {id: 0, label: UNLABELED, length: 0.03458629747129148, volume: 0.0009916945580761127,
  height: 0.44571428571428573}
- {id: 1, label: ARM_A, length: 0.15872295996286012, volume: 0.11168959960332217,
  height: 0.6124223602484471}
- {id: 2, label: LEG_B, length: 0.2836623107771152, volume: 0.2246188174042395, height: 0.2569047619047619}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.13202616803965408, volume: 0.22362712284616337,
  height: 0.8714285714285713}
- {id: 4, label: BODY_ARM, length: 0.10620170819092666, volume: 0.18792611875542334,
  height: 0.6422222222222224}
- {id: 5, label: LEG_A, length: 0.2848005555581525, volume: 0.25114664683277554, height: 0.2840882694541231}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
