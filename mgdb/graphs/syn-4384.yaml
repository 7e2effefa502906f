id: syn-4384
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1140
nodes:
- {id: 0, label: ARM_A, length: 0.17377838868161863, volume: 0.08878980891719744,
  height: 0.7075396825396826}
- {id: 1, label: HEAD, length: 0.08045851709015588, volume: 0.11184713375796176, height: 0.8571428571428571}
- {id: 2, label: BODY, length: 0.01244065571199401, volume: 0.018980891719745218,
  height: 0.75}
- {id: 3, label: BODY_LEGS, length: 0.17120505079575302, volume: 0.44853503184713367,
  height: 0.5474987974987975}
- {id: 4, label: ARM_B, length: 0.18923444736928977, volume: 0.1084076433121019, height: 0.8717357910906296}
- {id: 5, label: LEG_A, length: 0.17727029977497433, volume: 0.12420382165605093,
  height: 0.1701539201539202}
- {id: 6, label: LEG_B, length: 0.1679353555842071, volume: 0.09808917197452229, height: 0.16245039682539686}
- {id: 7, label: UNLABELED, length: 0.027677284992007178, volume: 0.0011464968152866241,
  height: 0.9857142857142855}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
