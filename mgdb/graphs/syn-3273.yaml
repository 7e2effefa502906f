id: syn-3273
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.16042982532392788, volume: 0.10333708286464192,
  height: 0.6598240469208211}
- {id: 1, label: LEG_B, length: 0.2579664724925488, volume: 0.2545931758530183, height: 0.24944684944684942}
- {id: 2, label: BODY, length: 0.07809766678255115, volume: 0.18710161229846267, height: 0.6236312706900943}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2714870390800529, volume: 0.22407199100112485,
  height: 0.8793706293706293}
- {id: 4, label: LEG_A, length: 0.2320189963209192, volume: 0.23089613798275216, height: 0.2598343685300208}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
