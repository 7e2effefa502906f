id: syn-1494
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.26849899068288113, volume: 0.25505913272010516,
  height: 0.2742448330683625}
- {id: 1, label: ARM_A, length: 0.18261990898906738, volume: 0.11064388961892249,
  height: 0.8171452702702703}
- {id: 2, label: BODY, length: 0.07735773886526202, volume: 0.19001314060446783, height: 0.7162162162162162}
- {id: 3, label: LEG_A, length: 0.2216444456465749, volume: 0.23495400788436271, height: 0.49406723796967705}
- {id: 4, label: HEAD_UPARM, length: 0.2498789158162147, volume: 0.20932982917214193,
  height: 0.9569453174104335}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
