id: syn-2016
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1720245155094049, volume: 0.1329747074367686, height: 0.550561797752809}
- {id: 1, label: LEG_B, length: 0.1673795979251959, volume: 0.0927708569271423, height: 0.3102573396158028}
- {id: 2, label: LEG_A, length: 0.06947105589145798, volume: 0.12835032087580217,
  height: 0.4537597234226447}
- {id: 3, label: HEAD, length: 0.0904632464032312, volume: 0.12287655719139297, height: 0.774619960343688}
- {id: 4, label: BODY, length: 0.08084043527515461, volume: 0.16742166855417137, height: 0.5793539325842697}
- {id: 5, label: ARM_A, length: 0.1729132897348212, volume: 0.10787089467723668, height: 0.8318231243204058}
- {id: 6, label: LEG_A, length: 0.24690785926073416, volume: 0.24773499433748583,
  height: 0.22269662921348315}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
