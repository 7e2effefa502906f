id: syn-0397
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.09768297269540628, volume: 0.08512224209898628,
  height: 0.7406349206349208}
- {id: 1, label: LEG_B, length: 0.2733772922023661, volume: 0.23151460942158614, height: 0.4201465201465203}
- {id: 2, label: BODY, length: 0.08737231598954537, volume: 0.15593321407274896, height: 0.6864468864468867}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2491293472804991, volume: 0.29695885509838993,
  height: 0.9445665445665443}
- {id: 4, label: LEG_A, length: 0.2924380718321832, volume: 0.23047107930828858, height: 0.2804347826086956}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
