id: syn-2190
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1946562497784218, volume: 0.10957423816727901, height: 0.8003857280617166}
- {id: 1, label: LEG_B, length: 0.21994113683059416, volume: 0.26583099200345794,
  height: 0.27566867989646243}
- {id: 2, label: BODY, length: 0.06677605602233123, volume: 0.1305381456667387, height: 0.5831381733021077}
- {id: 3, label: HEAD, length: 0.10085539344825513, volume: 0.12347813558101, height: 0.859744990892532}
- {id: 4, label: LEG_A, length: 0.2231149141419759, volume: 0.26222894604135144, height: 0.27248560035445274}
- {id: 5, label: ARM_A, length: 0.1946562497784218, volume: 0.10834954254016281, height: 0.8003857280617166}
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
