id: syn-0655
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19357090728020768, volume: 0.12092071611253197,
  height: 0.5867446393762182}
- {id: 1, label: LEG_B, length: 0.14074924637706798, volume: 0.07846547314578006,
  height: 0.17032163742690062}
- {id: 2, label: LEG_A, length: 0.0899532375932175, volume: 0.1773913043478261, height: 0.41729323308270677}
- {id: 3, label: BODY, length: 0.07681993076907688, volume: 0.1572378516624041, height: 0.5889724310776943}
- {id: 4, label: HEAD, length: 0.09330419662662774, volume: 0.12081841432225066, height: 0.8673245614035089}
- {id: 5, label: LEG_A, length: 0.231178280539359, volume: 0.251150895140665, height: 0.2588904694167853}
- {id: 6, label: ARM_A, length: 0.1744242008144431, volume: 0.0940153452685422, height: 0.6989473684210525}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
