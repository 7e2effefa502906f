id: syn-0241
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16597028864423288, volume: 0.09581027667984189,
  height: 0.8827220077220079}
- {id: 1, label: LEG_B, length: 0.2556023586253575, volume: 0.25233201581027664, height: 0.2596319723979298}
- {id: 2, label: HEAD, length: 0.08841551874245253, volume: 0.1117786561264822, height: 0.897804054054054}
- {id: 3, label: BODY, length: 0.07920826792840673, volume: 0.21185770750988142, height: 0.6697635135135135}
- {id: 4, label: LEG_A, length: 0.25603606933391004, volume: 0.2401581027667984, height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.15476749672564036, volume: 0.08806324110671936,
  height: 0.7545945945945947}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
