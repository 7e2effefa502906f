id: syn-1942
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2539847934342445, volume: 0.22620070657882174,
  height: 0.7526029877772747}
- {id: 1, label: LEG_B, length: 0.2288839715971824, volume: 0.23546261816098538, height: 0.32809861533265783}
- {id: 2, label: BODY, length: 0.07957535749909869, volume: 0.18743435500811612, height: 0.558732269503546}
- {id: 3, label: LEG_A, length: 0.24485659048104938, volume: 0.24644323498520004,
  height: 0.2109219858156029}
- {id: 4, label: ARM_A, length: 0.19269928698842495, volume: 0.10445908526687674,
  height: 0.8241725768321513}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
