id: syn-0246
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19325571945908548, volume: 0.14416259650228452,
  height: 0.6833746898263029}
- {id: 1, label: LEG_B, length: 0.22324278952179133, volume: 0.19820387584685675,
  height: 0.23461538461538461}
- {id: 2, label: UNLABELED, length: 0.01622594558763429, volume: 0.00976839451709469,
  height: 0.49401709401709404}
- {id: 3, label: BODY, length: 0.07627932514059377, volume: 0.1923743500866551, height: 0.631111111111111}
- {id: 4, label: HEAD, length: 0.08223501759761744, volume: 0.11186387269576176, height: 0.8836538461538461}
- {id: 5, label: LEG_A, length: 0.23838356478897427, volume: 0.24720340318260592,
  height: 0.2576312576312575}
- {id: 6, label: ARM_A, length: 0.1703776379043034, volume: 0.09642350716874112, height: 0.7016483516483518}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
