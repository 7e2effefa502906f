id: syn-3638
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_r+kick_r+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_r
  left_arm_pose: kick_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.0412205057501939, volume: 0.001729676303434643,
  height: 0.8284566838783706}
- {id: 1, label: ARM_B, length: 0.15364321899830152, volume: 0.10322461082283173,
  height: 0.839733935742972}
- {id: 2, label: LEG_B, length: 0.19004958031987193, volume: 0.22448727452433903,
  height: 0.45754446356855993}
- {id: 3, label: LOWBODY, length: 0.02954353642259104, volume: 0.04565109957993576,
  height: 0.7302543507362785}
- {id: 4, label: LOWBODY, length: 0.04273383038313296, volume: 0.06578947368421054,
  height: 0.6385542168674698}
- {id: 5, label: LEG_A, length: 0.23032748964424532, volume: 0.2712503088707685, height: 0.27247451343836876}
- {id: 6, label: BODY, length: 0.01486008560378171, volume: 0.013096120583148012,
  height: 0.783132530120482}
- {id: 7, label: HEAD, length: 0.0775851937113131, volume: 0.12855201383741044, height: 0.9031419796834397}
- {id: 8, label: LOWBODY, length: 0.051392680172019, volume: 0.05256980479367433,
  height: 0.672289156626506}
- {id: 9, label: ARM_A, length: 0.16864387899454947, volume: 0.0936496170002471, height: 0.8059667240390129}
edges:
- [0, 1]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 8]
- [6, 7]
- [6, 9]
- [7, 9]
