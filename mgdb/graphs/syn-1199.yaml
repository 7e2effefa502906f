id: syn-1199
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.268058776385252, volume: 0.24127291960507757,
  height: 0.8998581560283689}
- {id: 1, label: LEG_B, length: 0.21894773808937992, volume: 0.23369181946403386,
  height: 0.40493827160493834}
- {id: 2, label: BODY, length: 0.06878849328447746, volume: 0.16140691114245417, height: 0.6593650793650793}
- {id: 3, label: UNLABELED, length: 0.01397871416236908, volume: 0.004760225669957687,
  height: 0.7599999999999999}
- {id: 4, label: LEG_A, length: 0.23974139292414137, volume: 0.25229196050775743,
  height: 0.26824691358024677}
- {id: 5, label: ARM_A, length: 0.19048488515438017, volume: 0.10657616361071932,
  height: 0.8564705882352942}
edges:
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
