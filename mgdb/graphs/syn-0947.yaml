id: syn-0947
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18641707862941984, volume: 0.10137054989135885,
  height: 0.6679662118258609}
- {id: 1, label: LEG_B, length: 0.23868725417477332, volume: 0.2796256058833361, height: 0.24703651019440495}
- {id: 2, label: BODY, length: 0.06694762660940629, volume: 0.143657028246699, height: 0.6153846153846154}
- {id: 3, label: HEAD, length: 0.08376659981217821, volume: 0.1121510947685108, height: 0.8760233918128655}
- {id: 4, label: LEG_A, length: 0.2377643621448025, volume: 0.2652515460471336, height: 0.24703651019440495}
- {id: 5, label: ARM_A, length: 0.18641707862941986, volume: 0.09794417516296174,
  height: 0.6679662118258609}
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
