id: syn-0269
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l+arm_raised_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
  left_arm_pose: arm_raised_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1843953105877053, volume: 0.0998430141287284, height: 0.6770833333333334}
- {id: 1, label: LEG_B, length: 0.2347433948699112, volume: 0.21789638932496072, height: 0.22648083623693377}
- {id: 2, label: BODY, length: 0.09126287705173661, volume: 0.22244897959183674, height: 0.5602240896358543}
- {id: 3, label: HEAD, length: 0.07690799138257841, volume: 0.11114599686028256, height: 0.7671130952380951}
- {id: 4, label: LEG_A, length: 0.24594977218481187, volume: 0.2488226059654631, height: 0.22256728778467896}
- {id: 5, label: ARM_A, length: 0.16674065392325663, volume: 0.0998430141287284, height: 0.8281746031746032}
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
