id: syn-0347
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1807988290992499, volume: 0.09632034632034632, height: 0.8285140562248995}
- {id: 1, label: LOWBODY, length: 0.08741899590817698, volume: 0.183982683982684,
  height: 0.55475234270415}
- {id: 2, label: BODY, length: 0.023098166870997524, volume: 0.02767470624613482,
  height: 0.6676706827309238}
- {id: 3, label: HEAD_UPARM, length: 0.08520321995171988, volume: 0.14826839826839827,
  height: 0.7771084337349398}
- {id: 4, label: LEG_B, length: 0.27042967960898817, volume: 0.24860853432282004,
  height: 0.2252488213724462}
- {id: 5, label: LEG_A, length: 0.2480637407791815, volume: 0.21181199752628324, height: 0.23493975903614459}
- {id: 6, label: ARM_A, length: 0.10498736778168616, volume: 0.08333333333333334,
  height: 0.6088799643016509}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [4, 5]
