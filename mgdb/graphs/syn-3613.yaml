id: syn-3613
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l+knee_raised_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
  left_arm_pose: knee_raised_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02026027550658758, volume: 0.0013915779283639885,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.015107416930831593, volume: 0.0008470474346563408,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.17930005642621769, volume: 0.11078170377541144,
  height: 0.7921254587921255}
- {id: 3, label: LEG_B, length: 0.20334157843819925, volume: 0.2377783155856728, height: 0.2725194330132602}
- {id: 4, label: BODY, length: 0.06787658594642323, volume: 0.17406824782187805, height: 0.6484053497942387}
- {id: 5, label: HEAD, length: 0.09265033487907672, volume: 0.1359511132623427, height: 0.8820987654320988}
- {id: 6, label: LEG_A, length: 0.2240751789407711, volume: 0.2413480154888674, height: 0.2503832808843701}
- {id: 7, label: ARM_A, length: 0.15303025853719868, volume: 0.09722894482090999,
  height: 0.8082437275985663}
- {id: 8, label: UNLABELED, length: 0.03200219359830269, volume: 0.0004235237173281704,
  height: 0.7901234567901235}
- {id: 9, label: UNLABELED, length: 0.012356120796391437, volume: 0.00018151016456921588,
  height: 0.7777777777777777}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
