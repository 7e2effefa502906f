id: syn-0664
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1532793362144487, volume: 0.09449429489309849, height: 0.6110294117647059}
- {id: 1, label: LEG_B, length: 0.23434717166187835, volume: 0.23529411764705888,
  height: 0.34636989931107576}
- {id: 2, label: HEAD, length: 0.08368650352883156, volume: 0.11797939514788969, height: 0.7752941176470589}
- {id: 3, label: BODY, length: 0.07631730724441207, volume: 0.18965326243491748, height: 0.5830532212885154}
- {id: 4, label: LEG_A, length: 0.26455743472614934, volume: 0.2560097485321813, height: 0.226115978306216}
- {id: 5, label: ARM_A, length: 0.18781224662428, volume: 0.10656918134485434, height: 0.835496957403651}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
