id: syn-1570
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23771952359207202, volume: 0.09241886409736307,
  height: 0.7924448217317485}
- {id: 1, label: BODY_LEGS, length: 0.4350197573417163, volume: 0.7136156186612576,
  height: 0.37064777327935217}
- {id: 2, label: HEAD, length: 0.10457711336472832, volume: 0.10560344827586206, height: 0.907017543859649}
- {id: 3, label: ARM_A, length: 0.22268360570148324, volume: 0.08836206896551722,
  height: 0.7189849624060151}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
