id: syn-4562
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.20835493794172943, volume: 0.08788706739526411,
  height: 0.14309859154929577}
- {id: 1, label: BODY_LEGS, length: 0.3132561526166948, volume: 0.5506375227686703,
  height: 0.5704225352112676}
- {id: 2, label: LEG_A, length: 0.19849079070531736, volume: 0.07586520947176685,
  height: 0.17974513749161636}
- {id: 3, label: HEAD_UPARM, length: 0.11137122380344246, volume: 0.2034608378870674,
  height: 0.915492957746479}
- {id: 4, label: ARM_A, length: 0.16852689493281592, volume: 0.08214936247723133,
  height: 0.7168272794662713}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
