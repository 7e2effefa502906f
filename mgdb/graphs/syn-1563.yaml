id: syn-1563
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03917124116906533, volume: 0.004780241667773205,
  height: 0.7432432432432432}
- {id: 1, label: ARM_B, length: 0.1793365359078182, volume: 0.09812773868012217, height: 0.8161343161343162}
- {id: 2, label: LEG_B, length: 0.22753471004611875, volume: 0.22613198778382687,
  height: 0.27634611355541583}
- {id: 3, label: BODY, length: 0.08124610506691532, volume: 0.2319745053777719, height: 0.6759406465288819}
- {id: 4, label: HEAD, length: 0.07522620089036507, volume: 0.11432744655424247, height: 0.9045045045045045}
- {id: 5, label: LEG_A, length: 0.24719539135897453, volume: 0.2404727127871465, height: 0.2608778991757714}
- {id: 6, label: ARM_A, length: 0.15028981556074275, volume: 0.084185367149117, height: 0.7212212212212212}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
