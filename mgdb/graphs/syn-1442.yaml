id: syn-1442
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.037032788123209676, volume: 0.0047891446055607296,
  height: 0.7432432432432432}
- {id: 1, label: ARM_B, length: 0.16536002754970894, volume: 0.09538379672741785,
  height: 0.816722972972973}
- {id: 2, label: LEG_B, length: 0.21511303845200377, volume: 0.22588798722894773,
  height: 0.27634611355541583}
- {id: 3, label: BODY, length: 0.0841216544248199, volume: 0.225488891845151, height: 0.6826826826826827}
- {id: 4, label: HEAD, length: 0.06525154359078603, volume: 0.11028335772249567, height: 0.9111969111969112}
- {id: 5, label: LEG_A, length: 0.2307281321865531, volume: 0.24118664360782227, height: 0.2608778991757714}
- {id: 6, label: ARM_A, length: 0.16536002754970897, volume: 0.09232406545164294,
  height: 0.816722972972973}
- {id: 7, label: UNLABELED, length: 0.03703278812320962, volume: 0.00465611281096182,
  height: 0.7432432432432432}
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
- [6, 7]
