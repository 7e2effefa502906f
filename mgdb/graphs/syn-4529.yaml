id: syn-4529
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 375
nodes:
- {id: 0, label: UNLABELED, length: 0.03655285046174898, volume: 0.001638778678626876,
  height: 0.9042792792792792}
- {id: 1, label: ARM_A, length: 0.17014972483144145, volume: 0.1098844229774021, height: 0.8224276908487432}
- {id: 2, label: LEG_B, length: 0.17184168980298783, volume: 0.08651026392961877,
  height: 0.1486486486486486}
- {id: 3, label: LEG_A, length: 0.21308063903179306, volume: 0.07141624978437124,
  height: 0.16921269095182137}
- {id: 4, label: BODY_LEGS, length: 0.2849083821492026, volume: 0.5285492496118682,
  height: 0.5405405405405405}
- {id: 5, label: HEAD_UPARM, length: 0.12346671372282617, volume: 0.2020010350181128,
  height: 0.891891891891892}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
