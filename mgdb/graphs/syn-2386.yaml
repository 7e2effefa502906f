id: syn-2386
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17362039862914927, volume: 0.09460364719017492,
  height: 0.7368421052631579}
- {id: 1, label: BODY, length: 0.07795954487699347, volume: 0.17685150725716414, height: 0.6644736842105263}
- {id: 2, label: UNLABELED, length: 0.01385242605084456, volume: 0.007815407517677708,
  height: 0.7763157894736842}
- {id: 3, label: HEAD, length: 0.08461039558093868, volume: 0.13159657610718273, height: 0.894736842105263}
- {id: 4, label: LEG_B, length: 0.2596301734158984, volume: 0.25336806847785637, height: 0.2888888888888888}
- {id: 5, label: ARM_A, length: 0.13465719957038855, volume: 0.11678451804986974,
  height: 0.7177033492822966}
- {id: 6, label: LEG_A, length: 0.25566986187578705, volume: 0.21898027540007445,
  height: 0.2673572228443448}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
