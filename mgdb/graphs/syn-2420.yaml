id: syn-2420
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18766199317745072, volume: 0.11758893280632411,
  height: 0.8632478632478632}
- {id: 1, label: LEG_B, length: 0.22874889078430857, volume: 0.22430830039525693,
  height: 0.27630428446517047}
- {id: 2, label: BODY, length: 0.0738246414759682, volume: 0.17847370021283065, height: 0.6787345075016309}
- {id: 3, label: LEG_A, length: 0.2369228972192768, volume: 0.2516722408026756, height: 0.28906905227844565}
- {id: 4, label: UNLABELED, length: 0.014785424396218043, volume: 0.00790513833992095,
  height: 0.7929984779299847}
- {id: 5, label: HEAD, length: 0.07375307634782899, volume: 0.12199756764974158, height: 0.904109589041096}
- {id: 6, label: ARM_A, length: 0.18430307659894865, volume: 0.09805411979325022,
  height: 0.8668188736681888}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
