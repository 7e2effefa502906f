id: syn-0944
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01989441674784085, volume: 0.0010578279266572638,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.01947398918586067, volume: 0.0009696755994358251,
  height: 0.5743243243243243}
- {id: 2, label: ARM_B, length: 0.15951205188831008, volume: 0.10781029619181946,
  height: 0.7432432432432433}
- {id: 3, label: LEG_B, length: 0.21178220171856044, volume: 0.23307475317348378,
  height: 0.41078578578578584}
- {id: 4, label: BODY, length: 0.07630877887076508, volume: 0.17753878702397743, height: 0.6759759759759758}
- {id: 5, label: HEAD, length: 0.08131142142109977, volume: 0.1204160789844852, height: 0.897804054054054}
- {id: 6, label: LEG_A, length: 0.23283668234555144, volume: 0.2537023977433004, height: 0.2777436527436526}
- {id: 7, label: ARM_A, length: 0.1595120518883101, volume: 0.10357898448519041, height: 0.7432432432432433}
- {id: 8, label: UNLABELED, length: 0.01989441674784085, volume: 0.0009696755994358251,
  height: 0.5743243243243243}
- {id: 9, label: UNLABELED, length: 0.01947398918586067, volume: 0.0008815232722143865,
  height: 0.5743243243243243}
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
