id: syn-1916
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r+rest+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
  left_arm_pose: rest
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.25623833536163787, volume: 0.22631278538812785,
  height: 0.8955022892539725}
- {id: 1, label: LEG_B, length: 0.22826498474886328, volume: 0.23573059360730594,
  height: 0.39069720715290335}
- {id: 2, label: BODY, length: 0.07946686849953723, volume: 0.1876902587519026, height: 0.6648206751054851}
- {id: 3, label: LEG_A, length: 0.24419440776823464, volume: 0.2468607305936073, height: 0.2509704641350211}
- {id: 4, label: ARM_A, length: 0.1694724444947884, volume: 0.10283485540334855, height: 0.7330832942647287}
- {id: 5, label: UNLABELED, length: 0.02236295912693854, volume: 0.0005707762557077625,
  height: 0.6086497890295357}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
