id: syn-1950
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.27795480313070087, volume: 0.2255882633133276, height: 0.45102184637068354}
- {id: 1, label: BODY_ARM, length: 0.09596955621026923, volume: 0.2048204248833, height: 0.688023088023088}
- {id: 2, label: HEAD_UPARM, length: 0.11057573169458178, volume: 0.1795751167000095,
  height: 0.8955946014769544}
- {id: 3, label: LEG_A, length: 0.3252691001687585, volume: 0.2736972468324283, height: 0.2638994991936168}
- {id: 4, label: ARM_A, length: 0.19023080879568957, volume: 0.11631894827093454,
  height: 0.7088744588744588}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
