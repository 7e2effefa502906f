id: syn-3070
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18628597553616355, volume: 0.09719370294318962,
  height: 0.8753012048192771}
- {id: 1, label: LEG_B, length: 0.23328194839392435, volume: 0.25081755266560196,
  height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.07970644547732306, volume: 0.19765761654878702, height: 0.6753329105897274}
- {id: 3, label: HEAD, length: 0.07837774980559518, volume: 0.11689101832839, height: 0.9082998661311914}
- {id: 4, label: LEG_A, length: 0.23328194839392435, volume: 0.2410069206783786, height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.1890659323930696, volume: 0.09643318883565291, height: 0.8756024096385543}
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
