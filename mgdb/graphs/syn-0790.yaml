id: syn-0790
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2486073786302693, volume: 0.09039052215884161, height: 0.7932159165035877}
- {id: 1, label: BODY_LEGS, length: 0.4677647506786138, volume: 0.6431548924967091,
  height: 0.36372224846480866}
- {id: 2, label: BODY, length: 0.04038295570361067, volume: 0.041026766125493636,
  height: 0.7817351598173516}
- {id: 3, label: HEAD_UPARM, length: 0.11365574091829099, volume: 0.1396445809565599,
  height: 0.9103065883887802}
- {id: 4, label: ARM_A, length: 0.1295891740692152, volume: 0.0857832382623958, height: 0.7183219178082192}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
