id: syn-3136
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15181683027245685, volume: 0.10536988358993614,
  height: 0.6483430799220271}
- {id: 1, label: LEG_B, length: 0.24647991514199796, volume: 0.24228313931656023,
  height: 0.22799999999999998}
- {id: 2, label: BODY, length: 0.0760691362756031, volume: 0.18828389034923018, height: 0.5742690058479533}
- {id: 3, label: HEAD, length: 0.081610998648188, volume: 0.11475779196395042, height: 0.7678018575851393}
- {id: 4, label: LEG_A, length: 0.24764713244617617, volume: 0.2452872699962448, height: 0.23706140350877192}
- {id: 5, label: ARM_A, length: 0.19637598721557784, volume: 0.1040180247840781, height: 0.8371345029239766}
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
