id: syn-3629
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15442844146946239, volume: 0.09746074582924438,
  height: 0.818181818181818}
- {id: 1, label: BODY, length: 0.01834758317237848, volume: 0.022877821393523068,
  height: 0.7716450216450216}
- {id: 2, label: HEAD, length: 0.08000757518820854, volume: 0.12855740922473013, height: 0.8961038961038961}
- {id: 3, label: LOWBODY, length: 0.06851504246724197, volume: 0.16431550539744852,
  height: 0.6564625850340136}
- {id: 4, label: LEG_B, length: 0.21564324646650004, volume: 0.2276741903827282, height: 0.28658008658008655}
- {id: 5, label: LEG_A, length: 0.24052563818233208, volume: 0.24803729146221792,
  height: 0.2687312687312686}
- {id: 6, label: ARM_A, length: 0.168809215058109, volume: 0.10831697742885184, height: 0.8497580850522025}
- {id: 7, label: UNLABELED, length: 0.024297045142884416, volume: 0.000920019627085378,
  height: 0.854978354978355}
- {id: 8, label: UNLABELED, length: 0.029426212852883077, volume: 0.001840039254170756,
  height: 0.8385899814471243}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
