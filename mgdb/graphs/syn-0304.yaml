id: syn-0304
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1590804673388933, volume: 0.07863000482392667, height: 0.73950204384987}
- {id: 1, label: BODY, length: 0.016405772071261333, volume: 0.02958675028139572,
  height: 0.784219001610306}
- {id: 2, label: LEG_B, length: 0.24104036173429774, volume: 0.22238301977809938,
  height: 0.2757158006362672}
- {id: 3, label: HEAD, length: 0.07680623939764866, volume: 0.1111111111111111, height: 0.9054520358868186}
- {id: 4, label: LOWBODY, length: 0.07930058973385519, volume: 0.19504743527898374,
  height: 0.6601104209799863}
- {id: 5, label: LEG_A, length: 0.252547348941378, volume: 0.2592056600739669, height: 0.2706364209199746}
- {id: 6, label: ARM_A, length: 0.1748192207826657, volume: 0.10403601865251648, height: 0.8418263986286425}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
