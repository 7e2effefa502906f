id: syn-3749
topology: BODY+BODY_LEGS+HEAD_UPARM+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: BODY, length: 0.07345298127643769, volume: 0.04587155963302752, height: 0.7784090909090909}
- {id: 1, label: LEG_A, length: 0.24281974636206372, volume: 0.16111275525303342,
  height: 0.7434027777777777}
- {id: 2, label: UNLABELED, length: 0.015507222061292139, volume: 0.006333234684817993,
  height: 0.8125000000000001}
- {id: 3, label: LOWBODY, length: 0.09148037768530883, volume: 0.17046463450725066,
  height: 0.69375}
- {id: 4, label: HEAD_UPARM, length: 0.25193963121962015, volume: 0.21521160106540396,
  height: 0.9466463414634148}
- {id: 5, label: BODY_LEGS, length: 0.27382461943574393, volume: 0.3964486534477656,
  height: 0.27115384615384613}
- {id: 6, label: UNLABELED, length: 0.024044106866972406, volume: 0.0008878366380585971,
  height: 0.9687500000000001}
- {id: 7, label: UNLABELED, length: 0.02693131509256122, volume: 0.003669724770642202,
  height: 0.9925000000000002}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
