id: syn-4597
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2265
nodes:
- {id: 0, label: LEG_B, length: 0.2768769326112973, volume: 0.23756007393715342, height: 0.26680384087791503}
- {id: 1, label: BODY_ARM, length: 0.10295558983491769, volume: 0.23497227356746767,
  height: 0.6661825223916729}
- {id: 2, label: LEG_A, length: 0.2968998265313941, volume: 0.2525693160813309, height: 0.26135886453346774}
- {id: 3, label: HEAD_UPARM, length: 0.11199696126847944, volume: 0.1855083179297597,
  height: 0.8827160493827162}
- {id: 4, label: ARM_A, length: 0.16450079499212159, volume: 0.08739371534195933,
  height: 0.6745679012345679}
- {id: 5, label: UNLABELED, length: 0.04676989476178987, volume: 0.0019963031423290206,
  height: 0.5149911816578484}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
