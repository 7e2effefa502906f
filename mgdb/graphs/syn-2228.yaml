id: syn-2228
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.15566413191276865, volume: 0.10927176898522753,
  height: 0.6364705882352941}
- {id: 1, label: BODY, length: 0.08713581276266527, volume: 0.1709598396555564, height: 0.6179738562091505}
- {id: 2, label: LEG_B, length: 0.22292232796765205, volume: 0.22700616138371316,
  height: 0.27260348583877997}
- {id: 3, label: HEAD, length: 0.09291663479656327, volume: 0.1498032811224111, height: 0.8741830065359478}
- {id: 4, label: ARM_A, length: 0.15949715908136827, volume: 0.10578279266572638,
  height: 0.6760784313725491}
- {id: 5, label: LEG_A, length: 0.23301926850563784, volume: 0.23339024571301314,
  height: 0.2601626016260162}
- {id: 6, label: UNLABELED, length: 0.023459613833474016, volume: 0.0015589043129685992,
  height: 0.4791666666666667}
- {id: 7, label: UNLABELED, length: 0.025385051139870555, volume: 0.002227006161383713,
  height: 0.4803921568627451}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
