id: syn-1497
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.16872138494003877, volume: 0.10146443514644352,
  height: 0.7968223399133364}
- {id: 1, label: LEG_B, length: 0.2571444161295699, volume: 0.22541841004184102, height: 0.2623785832741056}
- {id: 2, label: BODY, length: 0.09405844384169856, volume: 0.23417887029288703, height: 0.6860434668761455}
- {id: 3, label: HEAD_UPARM, length: 0.2282138010733748, volume: 0.20188284518828453,
  height: 0.9555879140880961}
- {id: 4, label: LEG_A, length: 0.25186195401531797, volume: 0.23705543933054396,
  height: 0.3026910900045229}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
