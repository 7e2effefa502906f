id: syn-3784
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1050
nodes:
- {id: 0, label: BODY_ARM, length: 0.09471544397703763, volume: 0.1753656076651538,
  height: 0.6405925925925926}
- {id: 1, label: LEG_B, length: 0.3152022002103004, volume: 0.23298033282904687, height: 0.25629629629629613}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.14405195495969442, volume: 0.24319213313161875,
  height: 0.8731111111111111}
- {id: 3, label: LEG_A, length: 0.31021134043757903, volume: 0.23852748361069084,
  height: 0.2565986394557823}
- {id: 4, label: ARM_A, length: 0.1358190604153885, volume: 0.10993444276348967, height: 0.6330864197530864}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
