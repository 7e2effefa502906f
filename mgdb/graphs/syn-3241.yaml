id: syn-3241
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.03792297719460899, volume: 0.015417331206804892,
  height: 0.7860824742268041}
- {id: 1, label: HEAD_UPARM, length: 0.20630099129746926, volume: 0.15121136173767752,
  height: 0.7587137947962691}
- {id: 2, label: HEAD, length: 0.06310585201707279, volume: 0.056504898610161766,
  height: 0.7525773195876287}
- {id: 3, label: BODY, length: 0.07768453112485416, volume: 0.18796992481203006, height: 0.5824742268041236}
- {id: 4, label: UNLABELED, length: 0.01069993777201538, volume: 0.004936583883952305,
  height: 0.6804123711340206}
- {id: 5, label: ARM_A, length: 0.15848738242092034, volume: 0.09964304701146807,
  height: 0.8405283505154639}
- {id: 6, label: LEG_B, length: 0.20775935745082855, volume: 0.23444976076555024,
  height: 0.353460972017673}
- {id: 7, label: LEG_A, length: 0.23803897072223038, volume: 0.24986709197235513,
  height: 0.22913829994164556}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
