id: syn-3714
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.0314332634422486, volume: 0.0007162896197695934,
  height: 0.7882352941176473}
- {id: 1, label: ARM_A, length: 0.1587825260970739, volume: 0.10213096161881453, height: 0.8051470588235293}
- {id: 2, label: LEG_B, length: 0.2356305316073061, volume: 0.24550826717602814, height: 0.26126526082130963}
- {id: 3, label: BODY, length: 0.07142913454340523, volume: 0.1679102250343222, height: 0.6535947712418301}
- {id: 4, label: HEAD_UPARM, length: 0.26745933216822404, volume: 0.24729899122545215,
  height: 0.8961937716262977}
- {id: 5, label: LEG_A, length: 0.23526521214174215, volume: 0.23643526532561332,
  height: 0.26126526082130963}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
