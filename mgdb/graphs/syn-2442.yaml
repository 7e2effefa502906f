id: syn-2442
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.024055051236138356, volume: 0.0008031542056074765,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.1931250308102142, volume: 0.10455607476635514, height: 0.7831253713606654}
- {id: 2, label: BODY, length: 0.06625531222984837, volume: 0.13741238317757007, height: 0.523109243697479}
- {id: 3, label: LEG_B, length: 0.20882666620642334, volume: 0.2661360981308411, height: 0.24729102167182662}
- {id: 4, label: HEAD, length: 0.09575878294635881, volume: 0.12470794392523364, height: 0.7712418300653596}
- {id: 5, label: LEG_A, length: 0.2118400603570952, volume: 0.25992990654205606, height: 0.2444356120826709}
- {id: 6, label: ARM_A, length: 0.2001390962139217, volume: 0.10645443925233644, height: 0.7542016806722687}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
