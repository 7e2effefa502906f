id: syn-2288
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.28267070703662966, volume: 0.19201686782027047,
  height: 0.7885405001866368}
- {id: 1, label: LEG_B, length: 0.24602520702718136, volume: 0.21608259415442782,
  height: 0.2764177886576906}
- {id: 2, label: BODY, length: 0.059049498319966476, volume: 0.03315399156608986,
  height: 0.8472886762360448}
- {id: 3, label: LOWBODY, length: 0.08981178101948353, volume: 0.1932528718918133,
  height: 0.6781189083820665}
- {id: 4, label: HEAD, length: 0.06923768672390171, volume: 0.13334302748291407, height: 0.912907268170426}
- {id: 5, label: LEG_A, length: 0.25320511987283734, volume: 0.23215064708448452,
  height: 0.26717058603956695}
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
