id: syn-1213
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2768880977633477, volume: 0.24765694076038902,
  height: 0.7584480600750939}
- {id: 1, label: LOWBODY, length: 0.06920594402912311, volume: 0.15561450044208663,
  height: 0.575867269984917}
- {id: 2, label: BODY, length: 0.019298243039149142, volume: 0.015649867374005304,
  height: 0.6647058823529411}
- {id: 3, label: LEG_B, length: 0.22303959140570337, volume: 0.2236074270557029, height: 0.35729847494553385}
- {id: 4, label: ARM_A, length: 0.16483261128617113, volume: 0.09840848806366048,
  height: 0.8411764705882354}
- {id: 5, label: LEG_A, length: 0.24673551247650555, volume: 0.2590627763041556, height: 0.23668845315904127}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
