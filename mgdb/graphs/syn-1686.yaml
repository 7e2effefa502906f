id: syn-1686
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.11315476839759407, volume: 0.09556662833780503,
  height: 0.7452702702702704}
- {id: 1, label: LEG_B, length: 0.2502319783325401, volume: 0.22626804650568547, height: 0.41565315315315315}
- {id: 2, label: BODY, length: 0.08560638980326277, volume: 0.1728631659639709, height: 0.7021021021021021}
- {id: 3, label: HEAD_UPARM, length: 0.2732520579796703, volume: 0.25986968187044845,
  height: 0.95015015015015}
- {id: 4, label: LEG_A, length: 0.2777548054869328, volume: 0.24543247732209023, height: 0.26765765765765764}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
