id: syn-1965
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2081710115143044, volume: 0.10408181735903702, height: 0.7916666666666667}
- {id: 1, label: LEG_B, length: 0.23671824888161305, volume: 0.2604760611820074, height: 0.2263271162123386}
- {id: 2, label: BODY, length: 0.07040901992486394, volume: 0.16363471807403385, height: 0.5303921568627451}
- {id: 3, label: HEAD, length: 0.08667567242833941, volume: 0.11304190424472803, height: 0.7785467128027684}
- {id: 4, label: LEG_A, length: 0.23281127124281856, volume: 0.25794189519413524,
  height: 0.2212885154061625}
- {id: 5, label: ARM_A, length: 0.16521477600806053, volume: 0.10082360394605847,
  height: 0.6260504201680672}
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
