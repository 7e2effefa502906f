id: syn-0583
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.24072046065863292, volume: 0.10083944320476039,
  height: 0.6536502546689305}
- {id: 1, label: LEG_B, length: 0.27194942522230864, volume: 0.2636276697481671, height: 0.2534113060428851}
- {id: 2, label: BODY_ARM, length: 0.10156791817841908, volume: 0.2102858357241526,
  height: 0.6052631578947368}
- {id: 3, label: HEAD_UPARM, length: 0.10696965911680341, volume: 0.16236319200935076,
  height: 0.868421052631579}
- {id: 4, label: LEG_A, length: 0.27879253682383603, volume: 0.2628838593135693, height: 0.26315789473684215}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
