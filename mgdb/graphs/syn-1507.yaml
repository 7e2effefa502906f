id: syn-1507
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03848930367571081, volume: 0.004788507581803671,
  height: 0.7432432432432432}
- {id: 1, label: ARM_B, length: 0.17186370885738822, volume: 0.0933758978451716, height: 0.816722972972973}
- {id: 2, label: LEG_B, length: 0.22357352716834625, volume: 0.22585794094173983,
  height: 0.27634611355541583}
- {id: 3, label: BODY, length: 0.08743019542811221, volume: 0.22519287044426708, height: 0.6826826826826827}
- {id: 4, label: HEAD, length: 0.07015532639611903, volume: 0.11093375897845172, height: 0.9111969111969112}
- {id: 5, label: LEG_A, length: 0.24289193299204243, volume: 0.24035647778664537,
  height: 0.2608778991757714}
- {id: 6, label: ARM_A, length: 0.16559600548228107, volume: 0.09949454642192072,
  height: 0.8509418509418509}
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
