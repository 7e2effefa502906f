id: syn-1059
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.18027798738073156, volume: 0.12458674090829996,
  height: 0.8206248988181966}
- {id: 1, label: LEG_B, length: 0.23368598030110482, volume: 0.22968505307116752,
  height: 0.42736045905059994}
- {id: 2, label: BODY, length: 0.08147881959664867, volume: 0.17826692187228116, height: 0.7042253521126761}
- {id: 3, label: HEAD_UPARM, length: 0.2514556903461007, volume: 0.21741778319123015,
  height: 0.9589201877934272}
- {id: 4, label: LEG_A, length: 0.25310152237541406, volume: 0.25004350095702105,
  height: 0.2894793000426802}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
