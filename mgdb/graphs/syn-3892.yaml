id: syn-3892
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1530
nodes:
- {id: 0, label: LEG_B, length: 0.30018644355998225, volume: 0.17878948765595967,
  height: 0.22674301788225834}
- {id: 1, label: BODY_ARM, length: 0.16247224557836493, volume: 0.3908946110963632,
  height: 0.6454008438818566}
- {id: 2, label: LEG_A, length: 0.25490845975882415, volume: 0.16817095832227236,
  height: 0.23491561181434592}
- {id: 3, label: HEAD_UPARM, length: 0.11206218436510433, volume: 0.16392354658879746,
  height: 0.9045358649789029}
- {id: 4, label: ARM_A, length: 0.1703706667377244, volume: 0.09822139633660738, height: 0.6826270409099249}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
