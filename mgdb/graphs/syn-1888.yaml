id: syn-1888
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.021723566849317703, volume: 0.0013051179267269503,
  height: 0.6742424242424241}
- {id: 1, label: UNLABELED, length: 0.03640029834697207, volume: 0.003915353780180851,
  height: 0.6645021645021645}
- {id: 2, label: ARM_A, length: 0.15905494928374045, volume: 0.11102824648084271,
  height: 0.8}
- {id: 3, label: BODY, length: 0.08473121606125543, volume: 0.19679313880861374, height: 0.6666666666666665}
- {id: 4, label: HEAD_UPARM, length: 0.23297576180672033, volume: 0.2179546937634007,
  height: 0.9482029598308668}
- {id: 5, label: LEG_B, length: 0.24030549702597268, volume: 0.24899785587769177,
  height: 0.27343199436222687}
- {id: 6, label: LEG_A, length: 0.22480871062602126, volume: 0.22000559336254308,
  height: 0.2857142857142857}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
