id: syn-3588
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.016794784405106216, volume: 0.0003935016021136657,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.021047442200760935, volume: 0.0007870032042273314,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.2043958935237227, volume: 0.1034909213558941, height: 0.7645316549426138}
- {id: 3, label: LEG_A, length: 0.21877693173592117, volume: 0.2589802687053797, height: 0.21830832789736893}
- {id: 4, label: BODY, length: 0.06161358381446701, volume: 0.129967957726685, height: 0.5208991921320689}
- {id: 5, label: HEAD, length: 0.0889393795543291, volume: 0.13294732699983136, height: 0.7527036770007208}
- {id: 6, label: LEG_A, length: 0.08460973001134298, volume: 0.15532070380572263,
  height: 0.35746901500326156}
- {id: 7, label: ARM_A, length: 0.163633077135826, volume: 0.13148574962055204, height: 0.5034246575342465}
- {id: 8, label: LEG_B, length: 0.140189177618524, volume: 0.08662656697959413, height: 0.1467710371819961}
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
- [6, 7]
- [6, 8]
- [7, 8]
