id: syn-3818
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2100
nodes:
- {id: 0, label: UNLABELED, length: 0.03942715997986614, volume: 0.0049340076477118544,
  height: 0.4934210526315789}
- {id: 1, label: LOWARM_A, length: 0.09242785972290124, volume: 0.07006290859750833,
  height: 0.5910931174089068}
- {id: 2, label: LEG_B, length: 0.039948219904503576, volume: 0.027877143209571974,
  height: 0.5241228070175439}
- {id: 3, label: LEG_A, length: 0.26120480856716916, volume: 0.17046996422844454,
  height: 0.2512836970474968}
- {id: 4, label: LOWBODY, length: 0.034020645808145046, volume: 0.035278154681139755,
  height: 0.5394736842105263}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.20490021535486871, volume: 0.41457999259898853,
  height: 0.8026315789473686}
- {id: 6, label: BODY, length: 0.022416837075793616, volume: 0.018379178487726654,
  height: 0.5855263157894736}
- {id: 7, label: LEG_A, length: 0.3056542535867526, volume: 0.2584186505489084, height: 0.25402792696025783}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
