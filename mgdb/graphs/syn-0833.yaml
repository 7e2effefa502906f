id: syn-0833
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.1004356697681129, volume: 0.10084672166739037, height: 0.7426643192488264}
- {id: 1, label: LEG_B, length: 0.26679354758623786, volume: 0.233608336951802, height: 0.41957005189028923}
- {id: 2, label: BODY, length: 0.08051970299817857, volume: 0.1392748588797221, height: 0.6767786204405924}
- {id: 3, label: HEAD_UPARM, length: 0.2552660247732738, volume: 0.28842813721233174,
  height: 0.9366799085108944}
- {id: 4, label: LEG_A, length: 0.2969850548741968, volume: 0.2378419452887538, height: 0.27060233742882817}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
