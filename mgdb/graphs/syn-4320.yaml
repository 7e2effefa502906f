id: syn-4320
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.17853273772614808, volume: 0.08499621116443545,
  height: 0.7123809523809524}
- {id: 1, label: HEAD_UPARM, length: 0.12857265314946204, volume: 0.13829249810558222,
  height: 0.9057777777777778}
- {id: 2, label: BODY_LEGS, length: 0.5029563245741592, volume: 0.6745390250063148,
  height: 0.3935555555555555}
- {id: 3, label: ARM_B, length: 0.18993828455023073, volume: 0.1021722657236676, height: 0.7745454545454544}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
