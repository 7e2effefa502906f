id: syn-2437
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+kick_r+kick_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: kick_r
  left_arm_pose: kick_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24965224700587774, volume: 0.23188622754491017,
  height: 0.3949156256848564}
- {id: 1, label: ARM_B, length: 0.136386300902791, volume: 0.1154191616766467, height: 0.7092074592074591}
- {id: 2, label: BODY, length: 0.07205188983428197, volume: 0.1495508982035928, height: 0.6724664224664224}
- {id: 3, label: UNLABELED, length: 0.014374359075204096, volume: 0.006736526946107785,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.094259481064784, volume: 0.14154191616766468, height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.25745109003385364, volume: 0.2581586826347306, height: 0.27653133903133903}
- {id: 6, label: ARM_A, length: 0.1758246320832078, volume: 0.09670658682634731, height: 0.8052884615384616}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
