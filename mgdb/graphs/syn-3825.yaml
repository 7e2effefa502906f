id: syn-3825
topology: ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2250
nodes:
- {id: 0, label: LEG_B, length: 0.21461929468922591, volume: 0.10241273100616018,
  height: 0.17368810051736885}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.13147597560262841, volume: 0.21496406570841892,
  height: 0.8841463414634146}
- {id: 2, label: LEG_A, length: 0.2545787159875071, volume: 0.09124743326488707, height: 0.17257945306725797}
- {id: 3, label: BODY_LEGS, length: 0.24259781886591422, volume: 0.49858829568788504,
  height: 0.5670731707317073}
- {id: 4, label: ARM_A, length: 0.15672819485472428, volume: 0.09278747433264888,
  height: 0.7073170731707317}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
