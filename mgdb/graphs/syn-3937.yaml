id: syn-3937
topology: ARM*2+BODY+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2880
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2880
nodes:
- {id: 0, label: BODY_LEGS, length: 0.23220810129978942, volume: 0.18015824710894704,
  height: 0.15161064425770313}
- {id: 1, label: BODY_LEGS, length: 0.20871399104888938, volume: 0.48119293974437005,
  height: 0.597108843537415}
- {id: 2, label: ARM_A, length: 0.19135474405796932, volume: 0.11491174680462568,
  height: 0.7155172413793105}
- {id: 3, label: LOWBODY, length: 0.03526895051639966, volume: 0.04126597687157638,
  height: 0.8633928571428572}
- {id: 4, label: ARM_B, length: 0.1672537023577058, volume: 0.06987218502738891, height: 0.6852678571428572}
- {id: 5, label: BODY, length: 0.05385695601930137, volume: 0.017528910529519173,
  height: 0.7872023809523809}
- {id: 6, label: HEAD, length: 0.08063348275689226, volume: 0.09470480827754107, height: 0.9330357142857143}
- {id: 7, label: UNLABELED, length: 0.030710071943052822, volume: 0.0003651856360316494,
  height: 0.46428571428571436}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
