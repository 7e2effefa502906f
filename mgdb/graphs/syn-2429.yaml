id: syn-2429
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19135845275278207, volume: 0.10654349499615087,
  height: 0.8084042947056644}
- {id: 1, label: LEG_B, length: 0.2164890952211283, volume: 0.220554272517321, height: 0.28767123287671226}
- {id: 2, label: HEAD, length: 0.07764175428525362, volume: 0.12917628945342569, height: 0.8959760273972602}
- {id: 3, label: BODY, length: 0.06998586138693273, volume: 0.18160123171670514, height: 0.6658512720156556}
- {id: 4, label: LEG_A, length: 0.22368197554693303, volume: 0.2503464203233256, height: 0.2842465753424658}
- {id: 5, label: ARM_A, length: 0.1663497575712092, volume: 0.11031562740569668, height: 0.8539811643835615}
- {id: 6, label: UNLABELED, length: 0.018103816987220255, volume: 0.00038491147036181676,
  height: 0.8575342465753425}
- {id: 7, label: UNLABELED, length: 0.01704898969010393, volume: 0.00038491147036181676,
  height: 0.8438356164383561}
- {id: 8, label: UNLABELED, length: 0.019340296558437026, volume: 0.0006928406466512702,
  height: 0.836986301369863}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
