id: syn-1597
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.23403152167448724, volume: 0.10771829521829522,
  height: 0.7867579908675799}
- {id: 1, label: BODY_LEGS, length: 0.4083885176558461, volume: 0.6959459459459459,
  height: 0.36522315510384445}
- {id: 2, label: HEAD, length: 0.09871228584028613, volume: 0.10797817047817049, height: 0.904109589041096}
- {id: 3, label: BODY, length: 0.01351625902267394, volume: 0.017671517671517672,
  height: 0.7945205479452054}
- {id: 4, label: ARM_A, length: 0.2453514158067065, volume: 0.07068607068607069, height: 0.8630136986301369}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
