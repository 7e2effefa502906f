id: syn-2338
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1720371487788537, volume: 0.11066460587326121, height: 0.7278416347381865}
- {id: 1, label: LEG_B, length: 0.25130792931719587, volume: 0.25548686244204016,
  height: 0.23958333333333334}
- {id: 2, label: LOWBODY, length: 0.07388935259933534, volume: 0.1544049459041731,
  height: 0.5782716049382717}
- {id: 3, label: BODY, length: 0.01603047431703746, volume: 0.012287480680061823,
  height: 0.6765432098765433}
- {id: 4, label: LEG_A, length: 0.2226532570329451, volume: 0.2384080370942813, height: 0.40555555555555556}
- {id: 5, label: HEAD, length: 0.08824862299645186, volume: 0.13261205564142195, height: 0.7777777777777777}
- {id: 6, label: ARM_A, length: 0.17583321495818072, volume: 0.09613601236476044,
  height: 0.8444444444444444}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
