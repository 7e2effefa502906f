id: syn-0306
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19049225956855084, volume: 0.10794723294723295,
  height: 0.8176470588235295}
- {id: 1, label: HEAD, length: 0.0791154216892039, volume: 0.12017374517374518, height: 0.7524183006535949}
- {id: 2, label: BODY, length: 0.0652711337496058, volume: 0.16891891891891891, height: 0.5647058823529412}
- {id: 3, label: UNLABELED, length: 0.014956855318080399, volume: 0.005791505791505792,
  height: 0.6483660130718955}
- {id: 4, label: LEG_B, length: 0.25598513436941234, volume: 0.2997104247104247, height: 0.24117647058823533}
- {id: 5, label: ARM_A, length: 0.1782616637329807, volume: 0.08783783783783783, height: 0.7033523086654018}
- {id: 6, label: LEG_A, length: 0.21591753157216623, volume: 0.2096203346203346, height: 0.37970588235294117}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
