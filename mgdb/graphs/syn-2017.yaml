id: syn-2017
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18973069637319295, volume: 0.13493182886694877,
  height: 0.5137174211248287}
- {id: 1, label: LEG_B, length: 0.06328291434578058, volume: 0.12383638928067701,
  height: 0.38271604938271603}
- {id: 2, label: LEG_A, length: 0.17769059742871204, volume: 0.10625293841090737,
  height: 0.1647376543209877}
- {id: 3, label: HEAD, length: 0.08437824430147804, volume: 0.11791255289139632, height: 0.7469135802469136}
- {id: 4, label: BODY, length: 0.07726674469970903, volume: 0.17987776210625295, height: 0.537037037037037}
- {id: 5, label: UNLABELED, length: 0.010185726336356076, volume: 0.005453690644099671,
  height: 0.6419753086419754}
- {id: 6, label: ARM_A, length: 0.1663743757672165, volume: 0.09017395392571696, height: 0.8271604938271606}
- {id: 7, label: LEG_A, length: 0.23109070074755478, volume: 0.24156088387400093,
  height: 0.2377260981912145}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
