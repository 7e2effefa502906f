id: syn-0778
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16018429012344174, volume: 0.09863681702316303,
  height: 0.7638888888888886}
- {id: 1, label: BODY, length: 0.022794156128323514, volume: 0.020503158594702427,
  height: 0.7708333333333333}
- {id: 2, label: HEAD_UPARM, length: 0.09312409113868135, volume: 0.15582400531973845,
  height: 0.8958333333333334}
- {id: 3, label: LEG_B, length: 0.26944900942786915, volume: 0.23717167239277404,
  height: 0.27789069557362245}
- {id: 4, label: LOWBODY, length: 0.08514829377589365, volume: 0.16502271971628063,
  height: 0.6590608465608466}
- {id: 5, label: ARM_A, length: 0.09557025815491918, volume: 0.0920979718497174, height: 0.7181372549019607}
- {id: 6, label: LEG_A, length: 0.27372990125087143, volume: 0.2307436551036241, height: 0.260837542087542}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
