id: syn-3969
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3960
nodes:
- {id: 0, label: UNLABELED, length: 0.02590425086224306, volume: 0.0013486176668914365,
  height: 0.9848101265822785}
- {id: 1, label: ARM_A, length: 0.15902023681225883, volume: 0.09130141604855024,
  height: 0.8157524613220813}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.2762844868412185, volume: 0.23074848280512478,
  height: 0.798259493670886}
- {id: 3, label: BODY, length: 0.0791336051384672, volume: 0.194335805799056, height: 0.5762507534659433}
- {id: 4, label: LEG_B, length: 0.23185106903764585, volume: 0.2378961564396494, height: 0.2428504453820908}
- {id: 5, label: LEG_A, length: 0.22780635130816662, volume: 0.24436952124072828,
  height: 0.2304735114861696}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
