id: syn-1523
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.22451005876733385, volume: 0.094462126034373, height: 0.7928692699490658}
- {id: 1, label: BODY_LEGS, length: 0.4202921848337262, volume: 0.7178866963717376,
  height: 0.3771929824561402}
- {id: 2, label: HEAD, length: 0.09198072184912627, volume: 0.10006365372374282, height: 0.9135338345864662}
- {id: 3, label: ARM_A, length: 0.22728142209620644, volume: 0.08644175684277529,
  height: 0.7504537205081669}
- {id: 4, label: UNLABELED, length: 0.03593561245360713, volume: 0.001145767027371101,
  height: 0.5815789473684209}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
