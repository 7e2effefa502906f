id: syn-4381
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1320
nodes:
- {id: 0, label: ARM_A, length: 0.16002310362196376, volume: 0.09129080319653257,
  height: 0.8634567901234568}
- {id: 1, label: HEAD_UPARM, length: 0.22758230022932982, volume: 0.20465935256670728,
  height: 0.8578578578578576}
- {id: 2, label: BODY, length: 0.10975406195434502, volume: 0.22267370987403493, height: 0.6423001949317739}
- {id: 3, label: LEG_A, length: 0.24652356690253455, volume: 0.24935663009616688,
  height: 0.254428341384863}
- {id: 4, label: LEG_B, length: 0.25611696729182676, volume: 0.23201950426655832,
  height: 0.2716049382716048}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
