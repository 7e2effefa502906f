id: syn-1060
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.18272747213668017, volume: 0.11772901428073841,
  height: 0.7975186104218362}
- {id: 1, label: BODY, length: 0.0818428267084928, volume: 0.1937478230581679, height: 0.6692307692307692}
- {id: 2, label: LEG_B, length: 0.2690546775632448, volume: 0.25130616509926856, height: 0.27542213883677297}
- {id: 3, label: HEAD_UPARM, length: 0.21545495291385827, volume: 0.21865203761755486,
  height: 0.943035343035343}
- {id: 4, label: LEG_A, length: 0.2509200706777239, volume: 0.2185649599442703, height: 0.29005628517823634}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
