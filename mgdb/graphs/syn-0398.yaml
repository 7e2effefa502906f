id: syn-0398
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.17830640075705892, volume: 0.1103427078530813, height: 0.8834776334776336}
- {id: 1, label: LEG_B, length: 0.258668848589536, volume: 0.22944521284770247, height: 0.24481658692185004}
- {id: 2, label: BODY, length: 0.08994403480901389, volume: 0.21115721530659293, height: 0.6218062982768866}
- {id: 3, label: HEAD_UPARM, length: 0.21872860022566928, volume: 0.21530659289995394,
  height: 0.8841189674523006}
- {id: 4, label: LEG_A, length: 0.25435211561872184, volume: 0.23374827109266944,
  height: 0.2536075036075036}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
