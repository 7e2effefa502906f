id: syn-3707
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.16586251439431826, volume: 0.10994355710339859,
  height: 0.7280487804878049}
- {id: 1, label: LEG_B, length: 0.22684399380756964, volume: 0.23892158040110487,
  height: 0.275185577942736}
- {id: 2, label: BODY, length: 0.07341523632362401, volume: 0.1708298306713102, height: 0.6410060975609757}
- {id: 3, label: HEAD_UPARM, length: 0.289495663591387, volume: 0.24264440975141105,
  height: 0.8929539295392953}
- {id: 4, label: LEG_A, length: 0.24438259188310105, volume: 0.2376606220727753, height: 0.2474892395982783}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
