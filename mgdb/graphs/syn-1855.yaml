id: syn-1855
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18439640940062316, volume: 0.10515854235683862,
  height: 0.7360919540229887}
- {id: 1, label: LEG_B, length: 0.23774959768715295, volume: 0.24032181732134408,
  height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.02693646526723034, volume: 0.03170847136772362, height: 0.759111111111111}
- {id: 3, label: LOWBODY, length: 0.08097586486756107, volume: 0.15655466161855183,
  height: 0.6399999999999998}
- {id: 4, label: HEAD_UPARM, length: 0.09059203804118883, volume: 0.163369616658779,
  height: 0.8933333333333332}
- {id: 5, label: LEG_A, length: 0.2929394837728376, volume: 0.23161381921438715, height: 0.25711583924349873}
- {id: 6, label: ARM_A, length: 0.08641014096340593, volume: 0.07127307146237577,
  height: 0.7099259259259262}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
