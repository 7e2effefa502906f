id: syn-1258
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.17183053650505922, volume: 0.1025530073561229, height: 0.805}
- {id: 1, label: BODY, length: 0.07025368382446338, volume: 0.1873647771527477, height: 0.6466666666666666}
- {id: 2, label: LEG_B, length: 0.24546631111895306, volume: 0.23833838165296406,
  height: 0.24985507246376804}
- {id: 3, label: UNLABELED, length: 0.01360841913158641, volume: 0.0051060147122457804,
  height: 0.7599999999999999}
- {id: 4, label: HEAD_UPARM, length: 0.2565410501691758, volume: 0.23833838165296406,
  height: 0.8947517730496455}
- {id: 5, label: LEG_A, length: 0.24229999925076207, volume: 0.22829943747295542,
  height: 0.24985507246376804}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
