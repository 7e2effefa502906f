id: syn-3684
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.20212899674542067, volume: 0.11785778255418237,
  height: 0.8484464172479391}
- {id: 1, label: LEG_B, length: 0.2593382604977034, volume: 0.2483133321392322, height: 0.2676365840721376}
- {id: 2, label: BODY, length: 0.08727858075328937, volume: 0.15212848528270348, height: 0.6749350342546658}
- {id: 3, label: HEAD_UPARM, length: 0.0910031605531209, volume: 0.1613230640635262,
  height: 0.8969210174029452}
- {id: 4, label: ARM_A, length: 0.10642690265562746, volume: 0.08943817541345753,
  height: 0.7242302543507362}
- {id: 5, label: LEG_A, length: 0.2538240987948383, volume: 0.23093916054689836, height: 0.2621254247760272}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
