id: syn-2192
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1862385821747499, volume: 0.11663768992365256, height: 0.8211446740858507}
- {id: 1, label: LEG_B, length: 0.21182235680629333, volume: 0.23380452037191016,
  height: 0.27246732026143794}
- {id: 2, label: BODY, length: 0.08156926041280461, volume: 0.17665734371456646, height: 0.6112132352941175}
- {id: 3, label: HEAD, length: 0.08976684874160502, volume: 0.1279008239473883, height: 0.8741830065359478}
- {id: 4, label: LEG_A, length: 0.22491969068883386, volume: 0.23085645173482497,
  height: 0.2657563025210084}
- {id: 5, label: ARM_A, length: 0.20568326117571334, volume: 0.1141431703076574, height: 0.820220588235294}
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
