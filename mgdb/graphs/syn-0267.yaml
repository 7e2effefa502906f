id: syn-0267
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2288819287590349, volume: 0.23942322928220572, height: 0.3835667600373483}
- {id: 1, label: ARM_B, length: 0.18448001372394177, volume: 0.10236095705910317,
  height: 0.7778966131907309}
- {id: 2, label: BODY, length: 0.07253532817262859, volume: 0.1845983203929647, height: 0.5884967320261437}
- {id: 3, label: HEAD, length: 0.07627034123058103, volume: 0.11060053874187929, height: 0.7756862745098041}
- {id: 4, label: LEG_A, length: 0.25259208930190385, volume: 0.2617651719220409, height: 0.23103154305200327}
- {id: 5, label: ARM_A, length: 0.18524029881190993, volume: 0.1012517826018064, height: 0.8411764705882353}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
