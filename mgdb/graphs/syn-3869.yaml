id: syn-3869
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 840
nodes:
- {id: 0, label: BODY_LEGS, length: 0.21417117762169913, volume: 0.15867112929217803,
  height: 0.1226053639846743}
- {id: 1, label: BODY_LEGS, length: 0.24077303189636684, volume: 0.5228709557456304,
  height: 0.5735867446393761}
- {id: 2, label: LOWBODY, length: 0.016992369450756432, volume: 0.015371265650179747,
  height: 0.8641975308641976}
- {id: 3, label: ARM_A, length: 0.20298573823109986, volume: 0.10412792859799182,
  height: 0.7228607918263089}
- {id: 4, label: ARM_B, length: 0.1599159614417943, volume: 0.0854096938143052, height: 0.7351046698872785}
- {id: 5, label: UNLABELED, length: 0.024630265224453655, volume: 0.009545060121482584,
  height: 0.8842592592592594}
- {id: 6, label: BODY, length: 0.06374637623227757, volume: 0.013263914714268006,
  height: 0.8055555555555555}
- {id: 7, label: HEAD, length: 0.07678507990155216, volume: 0.0907400520639643, height: 0.9382716049382714}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
