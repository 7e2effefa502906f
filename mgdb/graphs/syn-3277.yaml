id: syn-3277
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.18781832755157202, volume: 0.10939766394381249,
  height: 0.7571059431524547}
- {id: 1, label: LEG_B, length: 0.22348527760942685, volume: 0.24078173906405068,
  height: 0.45230872935625205}
- {id: 2, label: BODY, length: 0.07539744902611374, volume: 0.1665012596381403, height: 0.6630186958504334}
- {id: 3, label: HEAD_UPARM, length: 0.2648522294492422, volume: 0.22749828231162683,
  height: 0.8911001788908766}
- {id: 4, label: LEG_A, length: 0.24844671636364518, volume: 0.2558210550423696, height: 0.2585198186339037}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
