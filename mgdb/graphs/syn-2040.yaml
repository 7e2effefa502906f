id: syn-2040
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.2034160210997384, volume: 0.09984741560175471, height: 0.8752941176470587}
- {id: 1, label: LEG_B, length: 0.28585014654548985, volume: 0.24432576769025366,
  height: 0.25711583924349873}
- {id: 2, label: BODY, length: 0.035191213210693184, volume: 0.052355521647911504,
  height: 0.7466666666666666}
- {id: 3, label: HEAD_UPARM, length: 0.09330555502476791, volume: 0.16612626358954796,
  height: 0.8933333333333332}
- {id: 4, label: LOWBODY, length: 0.06854050131071338, volume: 0.13885180240320427,
  height: 0.6325925925925925}
- {id: 5, label: LEG_A, length: 0.2328754779740879, volume: 0.22801831012778942, height: 0.2934472934472933}
- {id: 6, label: ARM_A, length: 0.08082108483450932, volume: 0.07047491893953843,
  height: 0.7019047619047619}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
