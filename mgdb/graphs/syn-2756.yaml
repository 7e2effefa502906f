id: syn-2756
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1583185106671072, volume: 0.10187152250885179, height: 0.6574074074074074}
- {id: 1, label: LEG_B, length: 0.25073738329406325, volume: 0.25928174001011633,
  height: 0.2452445652173912}
- {id: 2, label: BODY, length: 0.06946326322398706, volume: 0.1772382397572079, height: 0.6015625}
- {id: 3, label: UNLABELED, length: 0.012096049014487858, volume: 0.004855842185128983,
  height: 0.7343749999999999}
- {id: 4, label: HEAD, length: 0.08218482631745269, volume: 0.1088517956499747, height: 0.8749999999999999}
- {id: 5, label: LEG_A, length: 0.25345590827417064, volume: 0.2503793626707132, height: 0.24524456521739127}
- {id: 6, label: ARM_A, length: 0.17374405920873154, volume: 0.09752149721800708,
  height: 0.6901041666666666}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
