id: syn-0653
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16932405283098284, volume: 0.11358106613581066,
  height: 0.841932841932842}
- {id: 1, label: LEG_B, length: 0.2582458768558364, volume: 0.24308781243087813, height: 0.2723787617404637}
- {id: 2, label: BODY, length: 0.07364363792639046, volume: 0.18491484184914841, height: 0.675075075075075}
- {id: 3, label: UNLABELED, length: 0.012491969994043872, volume: 0.005529750055297501,
  height: 0.7837837837837838}
- {id: 4, label: HEAD, length: 0.08045827484669218, volume: 0.11844724618447246, height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.2649377730099377, volume: 0.24231364742313646, height: 0.26596161378770067}
- {id: 6, label: ARM_A, length: 0.14089841453611648, volume: 0.09212563592125636,
  height: 0.7585193889541716}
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
