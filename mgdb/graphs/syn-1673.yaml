id: syn-1673
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2715529536249825, volume: 0.2644266799900075, height: 0.23145979703356753}
- {id: 1, label: HEAD_UPARM, length: 0.10524716586962392, volume: 0.15813140144891333,
  height: 0.8606557377049181}
- {id: 2, label: BODY_ARM, length: 0.10602451365508797, volume: 0.23394953784661504,
  height: 0.5901639344262295}
- {id: 3, label: BODY, length: 0.020346851037013013, volume: 0.012490632025980516,
  height: 0.4467213114754098}
- {id: 4, label: ARM_A, length: 0.2417318001229211, volume: 0.15163627279540345, height: 0.6470588235294116}
- {id: 5, label: LEG_A, length: 0.25509671569037157, volume: 0.1793654758930802, height: 0.21479613282891966}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
