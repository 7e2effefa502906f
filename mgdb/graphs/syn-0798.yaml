id: syn-0798
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.1838456836620896, volume: 0.10345596432552953, height: 0.7031386224934612}
- {id: 1, label: LEG_B, length: 0.23184045637613276, volume: 0.22173913043478258,
  height: 0.2702702702702703}
- {id: 2, label: BODY, length: 0.07905072704561396, volume: 0.2060200668896321, height: 0.6427364864864864}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.26642910624037786, volume: 0.23232998885172795,
  height: 0.8901292596944772}
- {id: 4, label: LEG_A, length: 0.23883402667578588, volume: 0.23645484949832776,
  height: 0.2597597597597596}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
