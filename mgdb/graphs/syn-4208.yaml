id: syn-4208
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 900
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.10678285420681621, volume: 0.1553955078125,
  height: 0.902056277056277}
- {id: 1, label: ARM_A, length: 0.17179462212458874, volume: 0.117431640625, height: 0.6792929292929294}
- {id: 2, label: BODY_LEGS, length: 0.18562210287418016, volume: 0.41357421875, height: 0.6273849607182941}
- {id: 3, label: LEG_B, length: 0.27063729160751737, volume: 0.1583251953125, height: 0.24299384825700604}
- {id: 4, label: LEG_A, length: 0.26516312918689766, volume: 0.1552734375, height: 0.2337662337662338}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
