id: syn-3228
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24366291532345663, volume: 0.22087416394462592,
  height: 0.46128700849911264}
- {id: 1, label: BODY_ARM, length: 0.08608324689021557, volume: 0.19194275937159747,
  height: 0.6862745098039216}
- {id: 2, label: LEG_A, length: 0.3141177255435632, volume: 0.296935759838233, height: 0.2842799770510614}
- {id: 3, label: HEAD_UPARM, length: 0.10520899852751966, volume: 0.1944314823456214,
  height: 0.891566265060241}
- {id: 4, label: ARM_A, length: 0.1881159640232786, volume: 0.0920827500388863, height: 0.874854255732608}
- {id: 5, label: UNLABELED, length: 0.0232471970353172, volume: 0.0010888163011354799,
  height: 0.9156626506024097}
- {id: 6, label: UNLABELED, length: 0.03956395265664908, volume: 0.0026442681599004514,
  height: 0.9173838209982789}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
