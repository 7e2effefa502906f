id: syn-2356
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16971503126576826, volume: 0.09756838905775077,
  height: 0.7161764705882352}
- {id: 1, label: BODY, length: 0.011871874283127882, volume: 0.015501519756838906,
  height: 0.7352941176470589}
- {id: 2, label: HEAD, length: 0.08833623694752035, volume: 0.1345744680851064, height: 0.8750000000000002}
- {id: 3, label: LEG_B, length: 0.211596486955901, volume: 0.23541033434650457, height: 0.27246732026143794}
- {id: 4, label: LOWBODY, length: 0.07605983835779488, volume: 0.17469604863221885,
  height: 0.6102941176470588}
- {id: 5, label: ARM_A, length: 0.16338069015286696, volume: 0.10790273556231003,
  height: 0.8149509803921569}
- {id: 6, label: LEG_A, length: 0.22141719956120107, volume: 0.2320668693009119, height: 0.2657563025210084}
- {id: 7, label: UNLABELED, length: 0.02103829140361079, volume: 0.0011398176291793312,
  height: 0.832720588235294}
- {id: 8, label: UNLABELED, length: 0.03658435107220878, volume: 0.0011398176291793312,
  height: 0.801470588235294}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
