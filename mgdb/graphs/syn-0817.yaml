id: syn-0817
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.1967218208827317, volume: 0.0889423076923077, height: 0.7704109589041096}
- {id: 1, label: BODY, length: 0.019344775844681247, volume: 0.015515734265734266,
  height: 0.7945205479452054}
- {id: 2, label: HEAD, length: 0.10135959201897128, volume: 0.10795454545454544, height: 0.904109589041096}
- {id: 3, label: LOWBODY, length: 0.11216469864351962, volume: 0.22508741258741255,
  height: 0.6643835616438356}
- {id: 4, label: BODY_LEGS, length: 0.2882054788778028, volume: 0.38035402097902093,
  height: 0.2612296909843899}
- {id: 5, label: LEG_A, length: 0.28220363373229335, volume: 0.182145979020979, height: 0.7248186946011282}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
