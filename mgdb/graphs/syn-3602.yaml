id: syn-3602
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.015605960424128231, volume: 0.00040406372662202733,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.019557592529400748, volume: 0.0008081274532440547,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.1899276673188929, volume: 0.10615331332255833, height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.20278497152744537, volume: 0.2710690371738629, height: 0.21830832789736893}
- {id: 4, label: BODY, length: 0.05328210977138674, volume: 0.13940198568459944, height: 0.5208991921320689}
- {id: 5, label: HEAD, length: 0.08264377821065583, volume: 0.12029554375432928, height: 0.7527036770007208}
- {id: 6, label: LEG_A, length: 0.202664975083876, volume: 0.25496421149849924, height: 0.2142777592159483}
- {id: 7, label: ARM_A, length: 0.16846178221670285, volume: 0.10546063264834914,
  height: 0.6042547818950824}
- {id: 8, label: UNLABELED, length: 0.032936823910382655, volume: 0.0009235742322789197,
  height: 0.4160469667318982}
- {id: 9, label: UNLABELED, length: 0.03213433900712869, volume: 0.0005195105056568923,
  height: 0.41731898238747567}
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
