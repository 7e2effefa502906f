id: syn-0535
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2258937287298008, volume: 0.10212859821330098, height: 0.6224747474747475}
- {id: 1, label: BODY_LEGS, length: 0.3952958366391048, volume: 0.6770706959302967,
  height: 0.3075885978428351}
- {id: 2, label: HEAD, length: 0.1144586605481669, volume: 0.11856181758023601, height: 0.7436079545454545}
- {id: 3, label: ARM_A, length: 0.26435177408292765, volume: 0.10223888827616631,
  height: 0.8285123966942148}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
