id: syn-3217
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19832894016925312, volume: 0.10121488230827637,
  height: 0.9044001266223487}
- {id: 1, label: LEG_B, length: 0.23554026204170972, volume: 0.23325740318906601,
  height: 0.27195517030032396}
- {id: 2, label: BODY, length: 0.08106270984857084, volume: 0.20447987851176913, height: 0.6730681298582534}
- {id: 3, label: HEAD, length: 0.07632794696610329, volume: 0.11412300683371296, height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.24507199370069868, volume: 0.24548215641609716,
  height: 0.26724279835390946}
- {id: 5, label: ARM_A, length: 0.16366814727366447, volume: 0.10144267274107818,
  height: 0.8102292768959435}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
