id: syn-0977
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15591056417521384, volume: 0.10229231299551879,
  height: 0.6784175479827652}
- {id: 1, label: LEG_B, length: 0.22069474257195473, volume: 0.21596001378834886,
  height: 0.4092664092664094}
- {id: 2, label: LOWBODY, length: 0.05941588937311044, volume: 0.13986556359875907,
  height: 0.6561561561561563}
- {id: 3, label: LEG_A, length: 0.25191440374990576, volume: 0.26568424681144437,
  height: 0.27849588719153934}
- {id: 4, label: BODY, length: 0.015148947409827834, volume: 0.018872802481902793,
  height: 0.755255255255255}
- {id: 5, label: HEAD_UPARM, length: 0.10378126397110794, volume: 0.15847983453981387,
  height: 0.8851351351351352}
- {id: 6, label: ARM_A, length: 0.1481297932613217, volume: 0.09505342985177526, height: 0.7004504504504504}
- {id: 7, label: UNLABELED, length: 0.020936353057209967, volume: 0.0006894174422612892,
  height: 0.5337837837837838}
- {id: 8, label: UNLABELED, length: 0.024068042430347648, volume: 0.0031023784901758017,
  height: 0.5270270270270271}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
