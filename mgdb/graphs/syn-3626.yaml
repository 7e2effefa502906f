id: syn-3626
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LOWARM_A, length: 0.05599217567144763, volume: 0.014801729914113418,
  height: 0.6346564233888177}
- {id: 1, label: UNLABELED, length: 0.014987645550507344, volume: 0.003959310470853383,
  height: 0.730829420970266}
- {id: 2, label: ARM_B, length: 0.0589799155018979, volume: 0.07138941341292562, height: 0.790012804097311}
- {id: 3, label: UNLABELED, length: 0.05518316574986061, volume: 0.006334896753365413,
  height: 0.7446009389671363}
- {id: 4, label: BODY, length: 0.01815185887694862, volume: 0.01851739050983736, height: 0.7523474178403756}
- {id: 5, label: HEAD, length: 0.0791540880484779, volume: 0.12852530913077906, height: 0.8873239436619719}
- {id: 6, label: LOWBODY, length: 0.07396805430735867, volume: 0.16616921483827737,
  height: 0.6274312541918176}
- {id: 7, label: LEG_B, length: 0.23315620613610458, volume: 0.23043186940366692,
  height: 0.2647247119078105}
- {id: 8, label: LEG_A, length: 0.2336406627000804, volume: 0.2480355728817689, height: 0.2969244035642426}
- {id: 9, label: ARM_A, length: 0.1767862274573164, volume: 0.11183529268441249, height: 0.8406364110589463}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 9]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
