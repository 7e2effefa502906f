id: syn-2005
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1637151565886648, volume: 0.10630818924567738, height: 0.6852968460111316}
- {id: 1, label: LEG_B, length: 0.22790047057111568, volume: 0.23389701691050732,
  height: 0.3994298384542287}
- {id: 2, label: HEAD, length: 0.07970966200906035, volume: 0.12711381341440245, height: 0.8957219251336896}
- {id: 3, label: BODY, length: 0.0759281365173822, volume: 0.16901007030210907, height: 0.6822240259740261}
- {id: 4, label: LEG_A, length: 0.2553581076196084, volume: 0.2669580087402622, height: 0.2638146167557932}
- {id: 5, label: ARM_A, length: 0.19738846669416849, volume: 0.09671290138704162,
  height: 0.876272376272376}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
