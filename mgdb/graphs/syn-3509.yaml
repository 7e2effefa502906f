id: syn-3509
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18378689950089058, volume: 0.11036250894347722,
  height: 0.7248995983935742}
- {id: 1, label: LEG_B, length: 0.2366484293317945, volume: 0.2458263772954925, height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06787152078396483, volume: 0.16760076317672312, height: 0.6633593196314671}
- {id: 3, label: HEAD, length: 0.08863221715195513, volume: 0.12508943477223947, height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.23628153172671626, volume: 0.23670403052706893,
  height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.1867794015046786, volume: 0.11441688528499881, height: 0.8481293595434368}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
