id: syn-1413
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.026902838013606257, volume: 0.0010719549778909286,
  height: 0.491111111111111}
- {id: 1, label: ARM_B, length: 0.17204562209038066, volume: 0.10062977354951091,
  height: 0.6360153256704982}
- {id: 2, label: LEG_B, length: 0.2249618430642349, volume: 0.23784001071954977, height: 0.34175925925925926}
- {id: 3, label: BODY, length: 0.0784526983595542, volume: 0.20326946268256732, height: 0.5891067538126362}
- {id: 4, label: LEG_A, length: 0.24746120120412016, volume: 0.256599222832641, height: 0.22007407407407406}
- {id: 5, label: HEAD, length: 0.07918208726744323, volume: 0.10732949216132923, height: 0.7826388888888889}
- {id: 6, label: ARM_A, length: 0.1709937100006606, volume: 0.09326008307651078, height: 0.829861111111111}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
