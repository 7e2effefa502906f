id: syn-3804
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1620
nodes:
- {id: 0, label: ARM_A, length: 0.13304843181899914, volume: 0.09565660425423513,
  height: 0.6980519480519481}
- {id: 1, label: BODY_LEGS, length: 0.160100869046144, volume: 0.35103808432046874,
  height: 0.5909090909090908}
- {id: 2, label: LEG_A, length: 0.2411041948091414, volume: 0.14202012482486306, height: 0.18681318681318673}
- {id: 3, label: UNLABELED, length: 0.014795469210127888, volume: 0.005859126225958476,
  height: 0.7662337662337662}
- {id: 4, label: HEAD_UPARM, length: 0.1084275178828483, volume: 0.18023181760285312,
  height: 0.8896103896103894}
- {id: 5, label: LEG_B, length: 0.23256578493278152, volume: 0.13488727550630492,
  height: 0.20238095238095236}
- {id: 6, label: ARM_B, length: 0.10995773229995784, volume: 0.0903069672653165, height: 0.6826298701298701}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
