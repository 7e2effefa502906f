id: syn-3167
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1777077379681992, volume: 0.10643582988332707, height: 0.7334152334152333}
- {id: 1, label: LEG_B, length: 0.2514128423673878, volume: 0.2529168234851336, height: 0.25955955955955956}
- {id: 2, label: BODY, length: 0.07611359801273962, volume: 0.1875047045540083, height: 0.6489136195018549}
- {id: 3, label: HEAD, length: 0.0774293737013016, volume: 0.11802785095972902, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.12399210059778207, volume: 0.09363944298080543,
  height: 0.7291666666666667}
- {id: 5, label: LEG_A, length: 0.22612456101230638, volume: 0.2320662401204366, height: 0.2703681942812379}
- {id: 6, label: UNLABELED, length: 0.014652666584704224, volume: 0.0018065487391795258,
  height: 0.5844594594594594}
- {id: 7, label: UNLABELED, length: 0.052567119755579074, volume: 0.007602559277380505,
  height: 0.5202702702702703}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
