id: syn-0094
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24570663071745488, volume: 0.23192771084337346,
  height: 0.2582985489962233}
- {id: 1, label: LOWBODY, length: 0.08588144746361585, volume: 0.221147748890298,
  height: 0.6343482905982906}
- {id: 2, label: LEG_A, length: 0.25127034835046086, volume: 0.24714648065948, height: 0.26291763791763784}
- {id: 3, label: ARM_B, length: 0.1488673841103582, volume: 0.08449587824984145, height: 0.905982905982906}
- {id: 4, label: BODY, length: 0.014435316057674194, volume: 0.014743183259353199,
  height: 0.7535612535612536}
- {id: 5, label: HEAD, length: 0.07877796206058263, volume: 0.1047875713379835, height: 0.8525641025641025}
- {id: 6, label: ARM_A, length: 0.17506091123985346, volume: 0.09575142675967026,
  height: 0.7872312872312872}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
