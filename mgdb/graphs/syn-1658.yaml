id: syn-1658
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03805919775846911, volume: 0.004757499669618079,
  height: 0.7142857142857142}
- {id: 1, label: ARM_A, length: 0.16994318572292283, volume: 0.09277124355755254,
  height: 0.7849025974025974}
- {id: 2, label: HEAD_UPARM, length: 0.2465419118908502, volume: 0.21554116558741906,
  height: 0.8949745906267644}
- {id: 3, label: LEG_B, length: 0.23752519983752526, volume: 0.24448262191092904,
  height: 0.2507138251819102}
- {id: 4, label: BODY, length: 0.08645319036935457, volume: 0.22280956786044667, height: 0.656084656084656}
- {id: 5, label: LEG_A, length: 0.22147731442087792, volume: 0.21963790141403464,
  height: 0.26557938185845154}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
