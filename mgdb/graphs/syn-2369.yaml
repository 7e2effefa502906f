id: syn-2369
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2675320986781804, volume: 0.24481683554169914, height: 0.401098901098901}
- {id: 1, label: BODY_ARM, length: 0.12146788006232613, volume: 0.2524551831644583,
  height: 0.5934065934065935}
- {id: 2, label: LEG_A, length: 0.3065150665580092, volume: 0.257755261106781, height: 0.23695054945054944}
- {id: 3, label: HEAD_UPARM, length: 0.10440744399873754, volume: 0.16243180046765393,
  height: 0.7747252747252746}
- {id: 4, label: ARM_A, length: 0.20007751070274674, volume: 0.08254091971940763,
  height: 0.8461538461538461}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
