id: syn-4231
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.16311237876496104, volume: 0.07442235357334767,
  height: 0.745433789954338}
- {id: 1, label: BODY, length: 0.014105703104379313, volume: 0.016120365394948953,
  height: 0.7656012176560122}
- {id: 2, label: HEAD, length: 0.09120906546417996, volume: 0.11660397635679742, height: 0.8904109589041096}
- {id: 3, label: LOWBODY, length: 0.07952828974842013, volume: 0.20365394948952176,
  height: 0.636986301369863}
- {id: 4, label: LEG_B, length: 0.2238695363974011, volume: 0.24328318108543795, height: 0.2603910549116028}
- {id: 5, label: ARM_A, length: 0.19257319184428892, volume: 0.11485760343901129,
  height: 0.8186772720577407}
- {id: 6, label: LEG_A, length: 0.2356018346763695, volume: 0.231058570660935, height: 0.26074230183819225}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
