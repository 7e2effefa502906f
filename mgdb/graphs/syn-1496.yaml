id: syn-1496
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.23148298150817206, volume: 0.2313510693792384, height: 0.41599099099099096}
- {id: 1, label: ARM_A, length: 0.1976310538294299, volume: 0.10928534167970787, height: 0.8061776061776063}
- {id: 2, label: BODY, length: 0.07711128573660156, volume: 0.20187793427230047, height: 0.7156862745098042}
- {id: 3, label: LEG_A, length: 0.254634545494753, volume: 0.24973917579551383, height: 0.26765765765765764}
- {id: 4, label: HEAD_UPARM, length: 0.2391401334310435, volume: 0.20774647887323944,
  height: 0.9569453174104335}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
