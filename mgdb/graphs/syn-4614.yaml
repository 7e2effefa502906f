id: syn-4614
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2985
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2985
nodes:
- {id: 0, label: LEG_B, length: 0.24816709248144542, volume: 0.24811548855070406,
  height: 0.4123785020011435}
- {id: 1, label: LEG_A, length: 0.23307401281922083, volume: 0.22130564642298395,
  height: 0.36992567181246416}
- {id: 2, label: BODY, length: 0.07840811554634211, volume: 0.16384582562935573, height: 0.8688230008984723}
- {id: 3, label: ARM_B, length: 0.18658087419606778, volume: 0.10375480017067273,
  height: 0.7718160377358491}
- {id: 4, label: UNLABELED, length: 0.015266234557928865, volume: 0.004480159294552696,
  height: 0.9433962264150942}
- {id: 5, label: ARM_A, length: 0.1574640910062244, volume: 0.10411036836865312, height: 0.8047895500725688}
- {id: 6, label: HEAD, length: 0.08103957939277068, volume: 0.1543877115630778, height: 0.993340732519423}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
