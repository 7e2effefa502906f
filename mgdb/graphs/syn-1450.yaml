id: syn-1450
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.0159120333092892, volume: 0.001083570364350535,
  height: 0.4825581395348837}
- {id: 1, label: UNLABELED, length: 0.03486667823284548, volume: 0.002302587024244887,
  height: 0.4651162790697675}
- {id: 2, label: ARM_B, length: 0.16260337365584032, volume: 0.10781525125287823,
  height: 0.6325180433039295}
- {id: 3, label: HEAD, length: 0.08593861130284285, volume: 0.11255587159691181, height: 0.7845203488372092}
- {id: 4, label: BODY, length: 0.09069101325388006, volume: 0.2135988080725992, height: 0.5875322997416021}
- {id: 5, label: ARM_A, length: 0.14807617539078616, volume: 0.08126777732629012,
  height: 0.8486218776916451}
- {id: 6, label: LEG_B, length: 0.2240014593181301, volume: 0.24204253013680077, height: 0.24339323467230448}
- {id: 7, label: LEG_A, length: 0.2379106555363859, volume: 0.23933360422592442, height: 0.22464126669965356}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
