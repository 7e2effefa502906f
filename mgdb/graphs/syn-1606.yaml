id: syn-1606
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose+kick_r+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
  left_arm_pose: kick_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.16689698570826414, volume: 0.09481240688067182,
  height: 0.8307629870129869}
- {id: 1, label: LEG_B, length: 0.24229820836963123, volume: 0.24285520791006368,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08435248090795433, volume: 0.2205065691453339, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.070630496818633, volume: 0.11093051605038604, height: 0.908225108225108}
- {id: 4, label: LEG_A, length: 0.2387854070613867, volume: 0.2324258431531898, height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.1720763785815086, volume: 0.09521874576730327, height: 0.8122294372294372}
- {id: 6, label: UNLABELED, length: 0.02496004255262202, volume: 0.0032507110930516054,
  height: 0.7359307359307359}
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
