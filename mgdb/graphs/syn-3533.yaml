id: syn-3533
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.16888943412413865, volume: 0.09951030772021038,
  height: 0.8385362469649672}
- {id: 1, label: HEAD, length: 0.09417502237549724, volume: 0.12369264252463576, height: 0.7786738351254481}
- {id: 2, label: LEG_B, length: 0.2562719734649192, volume: 0.24073514297805448, height: 0.2182163187855787}
- {id: 3, label: BODY, length: 0.08263871424231652, volume: 0.18517622876488724, height: 0.5708412397216952}
- {id: 4, label: LEG_A, length: 0.2350358399781794, volume: 0.23880055619370047, height: 0.24263674614305755}
- {id: 5, label: ARM_A, length: 0.1629890158149491, volume: 0.11208512181851157, height: 0.6505376344086019}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
