id: syn-3269
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.15173033742910075, volume: 0.10495997606044735,
  height: 0.7332451499118164}
- {id: 1, label: LEG_B, length: 0.24633949099631833, volume: 0.24134061494725814,
  height: 0.25785714285714284}
- {id: 2, label: BODY, length: 0.07602579828813287, volume: 0.18755143263260265, height: 0.6494708994708995}
- {id: 3, label: HEAD_UPARM, length: 0.2783983299711397, volume: 0.22181491733373232,
  height: 0.8897124887690926}
- {id: 4, label: LEG_A, length: 0.24750604331530834, volume: 0.24433305902595942,
  height: 0.2681051587301587}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
