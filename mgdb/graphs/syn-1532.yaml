id: syn-1532
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16155563895900446, volume: 0.10373555495834452,
  height: 0.7021831215379603}
- {id: 1, label: LEG_B, length: 0.24498846075410344, volume: 0.24092985756517066,
  height: 0.21790651744568793}
- {id: 2, label: BODY, length: 0.08528905185672746, volume: 0.21741467347487234, height: 0.5651135005973715}
- {id: 3, label: HEAD, length: 0.07141471170722563, volume: 0.11354474603601182, height: 0.7519713261648744}
- {id: 4, label: LEG_A, length: 0.241436656590001, volume: 0.2304488040849234, height: 0.21790651744568793}
- {id: 5, label: ARM_A, length: 0.19531548013293815, volume: 0.09392636388067722,
  height: 0.8249701314217445}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
