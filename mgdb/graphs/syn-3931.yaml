id: syn-3931
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2700
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2700
nodes:
- {id: 0, label: LEG_A, length: 0.22287812295737952, volume: 0.18007662835249044,
  height: 0.32045277127244337}
- {id: 1, label: BODY_LEGS, length: 0.12136820527277516, volume: 0.32873563218390806,
  height: 0.7923497267759559}
- {id: 2, label: LEG_B, length: 0.18927513584404823, volume: 0.165389527458493, height: 0.4267262791852956}
- {id: 3, label: UNLABELED, length: 0.015586578921719437, volume: 0.009067688378033208,
  height: 0.8852459016393444}
- {id: 4, label: ARM_A, length: 0.18050068949439557, volume: 0.10523627075351215,
  height: 0.7688524590163934}
- {id: 5, label: ARM_B, length: 0.153522520005007, volume: 0.09693486590038315, height: 0.8087431693989069}
- {id: 6, label: HEAD, length: 0.08855578018501158, volume: 0.11328224776500641, height: 0.932377049180328}
- {id: 7, label: UNLABELED, length: 0.02831296731966352, volume: 0.0012771392081736912,
  height: 0.6557377049180328}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
