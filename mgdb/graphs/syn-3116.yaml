id: syn-3116
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1926653331225665, volume: 0.10598369481618213, height: 0.8487634749524414}
- {id: 1, label: LEG_B, length: 0.25337805301312694, volume: 0.26595908321796646,
  height: 0.2739848282016956}
- {id: 2, label: BODY, length: 0.07252894108412435, volume: 0.15805260729118598, height: 0.6867469879518072}
- {id: 3, label: UNLABELED, length: 0.012409396993160012, volume: 0.004691585909860021,
  height: 0.7951807228915664}
- {id: 4, label: LEG_A, length: 0.2164301654624684, volume: 0.24065528380249193, height: 0.4680460974332111}
- {id: 5, label: HEAD, length: 0.0761765217391731, volume: 0.12136594370096906, height: 0.9036144578313253}
- {id: 6, label: ARM_A, length: 0.1764115885853808, volume: 0.10329180126134441, height: 0.8521654184304787}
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
