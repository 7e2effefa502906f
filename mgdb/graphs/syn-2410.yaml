id: syn-2410
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.023061595500117663, volume: 0.0007909117054932412,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.1846279511068848, volume: 0.10202761000862813, height: 0.7829025549613784}
- {id: 2, label: BODY, length: 0.05229359697102173, volume: 0.0898763301696865, height: 0.5373774509803922}
- {id: 3, label: LEG_B, length: 0.20020228011219718, volume: 0.2553206787460454, height: 0.24729102167182662}
- {id: 4, label: LOWBODY, length: 0.04624707229837737, volume: 0.06154731090020132,
  height: 0.4764705882352941}
- {id: 5, label: UNLABELED, length: 0.01191892034433405, volume: 0.0016537244751222316,
  height: 0.44117647058823534}
- {id: 6, label: HEAD, length: 0.09482443656872135, volume: 0.13280126545872878, height: 0.7643188854489164}
- {id: 7, label: ARM_A, length: 0.18332679641179503, volume: 0.10562266321541558,
  height: 0.6838235294117647}
- {id: 8, label: LEG_A, length: 0.20349735068655073, volume: 0.25035950532067874,
  height: 0.2444356120826709}
edges:
- [0, 1]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 8]
- [4, 5]
- [5, 8]
- [6, 7]
