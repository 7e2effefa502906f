id: syn-1917
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17453435984042132, volume: 0.11098409069257882,
  height: 0.7120232708468004}
- {id: 1, label: LEG_B, length: 0.24484752240749383, volume: 0.2505477755549204, height: 0.22664835164835162}
- {id: 2, label: BODY, length: 0.06758021109126404, volume: 0.1762408307135372, height: 0.5659340659340659}
- {id: 3, label: UNLABELED, length: 0.013090556786016776, volume: 0.004096408497666,
  height: 0.6593406593406593}
- {id: 4, label: HEAD, length: 0.07823350586602305, volume: 0.11622368295703532, height: 0.7582417582417582}
- {id: 5, label: LEG_A, length: 0.24444653269255126, volume: 0.2410212441649995, height: 0.22664835164835162}
- {id: 6, label: ARM_A, length: 0.17726731131622972, volume: 0.10088596741926265,
  height: 0.8251748251748251}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
