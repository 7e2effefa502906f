id: syn-1787
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16732895351430754, volume: 0.10985507246376812,
  height: 0.8475935828877007}
- {id: 1, label: LEG_B, length: 0.2722084884684866, volume: 0.256231884057971, height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.08252545141809728, volume: 0.17198067632850242, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.07851246126571744, volume: 0.11855072463768117, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.23209569181908363, volume: 0.23429951690821257,
  height: 0.45306965761511214}
- {id: 5, label: ARM_A, length: 0.1673289535143075, volume: 0.10908212560386474, height: 0.8475935828877007}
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
