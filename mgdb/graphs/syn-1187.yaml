id: syn-1187
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_l+kick_r+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_l
  left_arm_pose: kick_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18582820059542776, volume: 0.11093189964157704,
  height: 0.7781168265039233}
- {id: 1, label: BODY, length: 0.07799088074205883, volume: 0.15788530465949818, height: 0.6765765765765764}
- {id: 2, label: LEG_B, length: 0.25948092304155834, volume: 0.27777777777777773,
  height: 0.2846463484761356}
- {id: 3, label: HEAD, length: 0.08558891056116825, volume: 0.12320788530465948, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.21054634766801547, volume: 0.22231182795698923,
  height: 0.4512802275960172}
- {id: 5, label: ARM_A, length: 0.1805647373917714, volume: 0.1078853046594982, height: 0.8038360941586746}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
