id: syn-1926
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19011642033019796, volume: 0.10381500634208216,
  height: 0.8326797385620915}
- {id: 1, label: LEG_B, length: 0.22214117651399234, volume: 0.2417796858230071, height: 0.4109625668449198}
- {id: 2, label: UNLABELED, length: 0.014440856456900478, volume: 0.004488242755390769,
  height: 0.7176470588235294}
- {id: 3, label: BODY, length: 0.07766962622751665, volume: 0.16704068689628254, height: 0.6176470588235294}
- {id: 4, label: HEAD, length: 0.07116443662041948, volume: 0.12381695775197578, height: 0.8176470588235294}
- {id: 5, label: LEG_A, length: 0.2543739018306033, volume: 0.25592740755195625, height: 0.23898500576701268}
- {id: 6, label: ARM_A, length: 0.17009358202036992, volume: 0.10313201287930529,
  height: 0.7674740484429067}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
