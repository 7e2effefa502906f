id: syn-2456
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025995352225217615, volume: 0.001541623843782117,
  height: 0.7945205479452053}
- {id: 1, label: UNLABELED, length: 0.021225116211902127, volume: 0.0012479812068712378,
  height: 0.8013698630136986}
- {id: 2, label: ARM_B, length: 0.18336291200641933, volume: 0.1013067097342534, height: 0.6490936764909367}
- {id: 3, label: HEAD, length: 0.08721435868821083, volume: 0.11723682278666862, height: 0.7111111111111111}
- {id: 4, label: LEG_B, length: 0.20125211741933793, volume: 0.24159447951842608,
  height: 0.22272957889396247}
- {id: 5, label: BODY, length: 0.06782806079532366, volume: 0.14307737483482602, height: 0.5011415525114155}
- {id: 6, label: ARM_A, length: 0.1929639220194868, volume: 0.10196740566730289, height: 0.8256278538812787}
- {id: 7, label: LEG_A, length: 0.22015816063410154, volume: 0.2920276024078696, height: 0.231915404950733}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
