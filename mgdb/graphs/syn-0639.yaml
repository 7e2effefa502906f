id: syn-0639
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.27596044854655327, volume: 0.23203559510567295,
  height: 0.8913043478260869}
- {id: 1, label: LEG_B, length: 0.2235253129019334, volume: 0.23403781979977753, height: 0.3929129129129129}
- {id: 2, label: BODY, length: 0.0702405953901002, volume: 0.16985539488320356, height: 0.6603174603174602}
- {id: 3, label: LEG_A, length: 0.2523405038701177, volume: 0.2566184649610679, height: 0.25626477541371145}
- {id: 4, label: ARM_A, length: 0.17793313929129545, volume: 0.10745272525027809,
  height: 0.8254545454545456}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
