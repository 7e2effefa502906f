id: syn-3623
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17472889324206722, volume: 0.10811146279401726,
  height: 0.7923259493670887}
- {id: 1, label: LEG_A, length: 0.1973406924445786, volume: 0.21100974368522313, height: 0.47419668938656256}
- {id: 2, label: HEAD, length: 0.08834029177134542, volume: 0.14299013219139825, height: 0.8917018284106891}
- {id: 3, label: BODY_LEGS, length: 0.2594931366275594, volume: 0.3172593557996649,
  height: 0.2981715893108297}
- {id: 4, label: BODY, length: 0.05873364336214559, volume: 0.10991125178427356, height: 0.690928270042194}
- {id: 5, label: ARM_A, length: 0.1675476650691975, volume: 0.10668404393967604, height: 0.8570364854802678}
- {id: 6, label: UNLABELED, length: 0.019462972924437178, volume: 0.0008068019611493825,
  height: 0.8639240506329112}
- {id: 7, label: UNLABELED, length: 0.03435270455866904, volume: 0.00322720784459753,
  height: 0.8553345388788426}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
