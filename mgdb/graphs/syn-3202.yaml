id: syn-3202
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: UNLABELED, length: 0.019606723050578978, volume: 0.0014111006585136407,
  height: 0.9744897959183675}
- {id: 1, label: UNLABELED, length: 0.023743696923049035, volume: 0.0020382565067419253,
  height: 0.979591836734694}
- {id: 2, label: ARM_B, length: 0.1685788219901448, volume: 0.10606773283160865, height: 0.7959183673469387}
- {id: 3, label: UNLABELED, length: 0.017208122572856054, volume: 0.007525870178739417,
  height: 0.6479591836734694}
- {id: 4, label: BODY, length: 0.062071131001634874, volume: 0.15169332079021638,
  height: 0.5711669283097854}
- {id: 5, label: HEAD, length: 0.07499157790507917, volume: 0.12221699592348699, height: 0.7397959183673469}
- {id: 6, label: BODY_LEGS, length: 0.2551578611817885, volume: 0.321574161179053,
  height: 0.24101068999028183}
- {id: 7, label: ARM_A, length: 0.16314980148871316, volume: 0.08952649733458765,
  height: 0.70466472303207}
- {id: 8, label: LEG_A, length: 0.18540123598118247, volume: 0.197162119786767, height: 0.3869255019080803}
- {id: 9, label: UNLABELED, length: 0.014445863833055779, volume: 0.00031357792411414236,
  height: 0.701530612244898}
- {id: 10, label: UNLABELED, length: 0.015645164071917222, volume: 0.00047036688617121356,
  height: 0.6938775510204082}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 8]
- [7, 9]
- [7, 10]
- [9, 10]
