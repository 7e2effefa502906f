id: syn-2905
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.18324099176662545, volume: 0.1056910569105691, height: 0.7890926640926641}
- {id: 1, label: LEG_B, length: 0.2450313819532962, volume: 0.259734702610184, height: 0.271596459096459}
- {id: 2, label: HEAD_UPARM, length: 0.25740362784623266, volume: 0.20678219940094136,
  height: 0.8983516483516482}
- {id: 3, label: BODY, length: 0.07554233733699751, volume: 0.17928968763371841, height: 0.6784547152194211}
- {id: 4, label: LEG_A, length: 0.23878166109684823, volume: 0.24850235344458707,
  height: 0.28579527048914805}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
