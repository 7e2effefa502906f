id: syn-0320
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1567709797352141, volume: 0.09804847340258106, height: 0.6721893491124258}
- {id: 1, label: LEG_B, length: 0.23619725290688676, volume: 0.23024866225999374,
  height: 0.24171864171864169}
- {id: 2, label: BODY, length: 0.08223067933483315, volume: 0.21104815864022664, height: 0.6233974358974358}
- {id: 3, label: HEAD, length: 0.07966507214005841, volume: 0.11299968523764559, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.2378467566102346, volume: 0.2461441611583255, height: 0.2572649572649572}
- {id: 5, label: ARM_A, length: 0.18010865871510168, volume: 0.09789109222536986,
  height: 0.7714529914529913}
- {id: 6, label: UNLABELED, length: 0.027180600557671394, volume: 0.003619767075857728,
  height: 0.6871794871794872}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
