id: syn-0263
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2302210882743554, volume: 0.24184566428003185, height: 0.41269841269841273}
- {id: 1, label: ARM_B, length: 0.18285940185615573, volume: 0.09960222752585522,
  height: 0.8373609512850019}
- {id: 2, label: BODY, length: 0.06971899892199394, volume: 0.1859984089101034, height: 0.6323488045007032}
- {id: 3, label: UNLABELED, length: 0.014126287056092222, volume: 0.007319013524264121,
  height: 0.7341772151898733}
- {id: 4, label: HEAD, length: 0.07730341387198562, volume: 0.10851233094669849, height: 0.8354430379746836}
- {id: 5, label: LEG_A, length: 0.2540699739986876, volume: 0.26284805091487673, height: 0.2485782425243073}
- {id: 6, label: ARM_A, length: 0.1717008360207295, volume: 0.09387430389817025, height: 0.7779056386651324}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
