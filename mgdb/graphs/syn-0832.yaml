id: syn-0832
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.17301637135233022, volume: 0.11442179884802835,
  height: 0.9102040816326532}
- {id: 1, label: LEG_B, length: 0.25125884204792354, volume: 0.22020381036774478,
  height: 0.28571428571428575}
- {id: 2, label: BODY, length: 0.08650990035334541, volume: 0.21145325653522376, height: 0.6857142857142857}
- {id: 3, label: HEAD_UPARM, length: 0.2303767096736144, volume: 0.21898537882144442,
  height: 0.9489285714285713}
- {id: 4, label: LEG_A, length: 0.25883817657278646, volume: 0.23493575542755873,
  height: 0.27460317460317446}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
