id: syn-0654
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.181620731796098, volume: 0.10509160391143081, height: 0.8333333333333333}
- {id: 1, label: LEG_B, length: 0.25432439201369295, volume: 0.24345284927503652,
  height: 0.22857142857142848}
- {id: 2, label: BODY, length: 0.08321637497820172, volume: 0.20827245138810832, height: 0.566220238095238}
- {id: 3, label: HEAD, length: 0.08592323522718301, volume: 0.1215016297628414, height: 0.7671130952380951}
- {id: 4, label: LEG_A, length: 0.24449789794695032, volume: 0.21895020793525904,
  height: 0.2380952380952381}
- {id: 5, label: ARM_A, length: 0.15041736803787406, volume: 0.1027312577273238, height: 0.6573498964803312}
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
