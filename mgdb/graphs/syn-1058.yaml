id: syn-1058
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.1809647895822925, volume: 0.1253982300884956, height: 0.8206248988181966}
- {id: 1, label: BODY, length: 0.07937155413423384, volume: 0.15982300884955752, height: 0.7048513302034429}
- {id: 2, label: LEG_B, length: 0.2689888170625317, volume: 0.27389380530973456, height: 0.2966736589751273}
- {id: 3, label: HEAD_UPARM, length: 0.2524136571186052, volume: 0.22221238938053098,
  height: 0.9589201877934272}
- {id: 4, label: LEG_A, length: 0.2182611821023368, volume: 0.21867256637168145, height: 0.4703484062268348}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
