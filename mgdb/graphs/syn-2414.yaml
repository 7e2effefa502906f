id: syn-2414
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.014486611851711385, volume: 0.0005302226935312831,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.018037779454830757, volume: 0.0018179063778215423,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.14717707804322283, volume: 0.10081805787001968,
  height: 0.8651693889897157}
- {id: 3, label: UNLABELED, length: 0.013252870662060235, volume: 0.000378730495379488,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.020892470010367196, volume: 0.0010604453870625662,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.22379956514795063, volume: 0.24246326314194822,
  height: 0.2673572228443448}
- {id: 6, label: LOWBODY, length: 0.06265652552792599, volume: 0.1576276321769429,
  height: 0.6583333333333334}
- {id: 7, label: BODY, length: 0.06226857471857615, volume: 0.039312225420390846,
  height: 0.757127192982456}
- {id: 8, label: UNLABELED, length: 0.014694794289419595, volume: 0.004696258142705651,
  height: 0.7755847953216376}
- {id: 9, label: LEG_A, length: 0.221801594238999, volume: 0.2383729737918497, height: 0.28289473684210525}
- {id: 10, label: HEAD, length: 0.07412804670841637, volume: 0.1297530677170126, height: 0.9007675438596491}
- {id: 11, label: ARM_A, length: 0.1268040893465199, volume: 0.08316921678533556,
  height: 0.8260796221322536}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 8]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [8, 10]
- [8, 11]
- [10, 11]
