id: syn-1260
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.19059730217529713, volume: 0.11143904838565422,
  height: 0.8580392156862744}
- {id: 1, label: BODY, length: 0.06706836334394632, volume: 0.13961184151685893, height: 0.66}
- {id: 2, label: UNLABELED, length: 0.01409142899633239, volume: 0.004829621679635095,
  height: 0.7599999999999999}
- {id: 3, label: LEG_B, length: 0.25309202504410244, volume: 0.27654055987836507,
  height: 0.28085106382978714}
- {id: 4, label: HEAD_UPARM, length: 0.26978857144158586, volume: 0.24362758250603697,
  height: 0.8998581560283689}
- {id: 5, label: LEG_A, length: 0.20536230899873575, volume: 0.22395134603344957,
  height: 0.44526315789473697}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
