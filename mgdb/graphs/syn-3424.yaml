id: syn-3424
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024242295422976786, volume: 0.0013296264958298075,
  height: 0.9761904761904762}
- {id: 1, label: UNLABELED, length: 0.01756947927856221, volume: 0.0010878762238607518,
  height: 0.9702380952380952}
- {id: 2, label: ARM_B, length: 0.17092384689005477, volume: 0.1006889882751118, height: 0.7942927170868347}
- {id: 3, label: LEG_B, length: 0.2387233047735743, volume: 0.24676659011241384, height: 0.2291005291005291}
- {id: 4, label: BODY, length: 0.0768347488603821, volume: 0.17454369636165837, height: 0.5605742296918768}
- {id: 5, label: HEAD, length: 0.08633634280829314, volume: 0.1223256376163423, height: 0.7906746031746031}
- {id: 6, label: LEG_A, length: 0.22905393456496886, volume: 0.239937144929288, height: 0.24677579365079366}
- {id: 7, label: ARM_A, length: 0.15631604740118768, volume: 0.11332043998549497,
  height: 0.6483990147783252}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
