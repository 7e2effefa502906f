id: syn-4068
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2310
nodes:
- {id: 0, label: LEG_B, length: 0.20388957530658955, volume: 0.14480838085134598,
  height: 0.18347379637702224}
- {id: 1, label: ARM_B, length: 0.16597909350705894, volume: 0.10316934093621537,
  height: 0.7907066052227342}
- {id: 2, label: BODY_LEGS, length: 0.14719232845845714, volume: 0.37289484153295316,
  height: 0.5162724014336918}
- {id: 3, label: LEG_A, length: 0.2016278484610923, volume: 0.14520620607346507, height: 0.19365079365079366}
- {id: 4, label: HEAD, length: 0.08095360904811076, volume: 0.12332581885691554, height: 0.7412186379928316}
- {id: 5, label: ARM_A, length: 0.20035754521869126, volume: 0.1105954117491049, height: 0.8228969006957622}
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
