id: syn-4083
topology: ARM+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 30
nodes:
- {id: 0, label: BODY_LEGS, length: 0.15769289599494193, volume: 0.196551724137931,
  height: 0.6690329218106996}
- {id: 1, label: BODY, length: 0.10269300824125098, volume: 0.18071519795657726, height: 0.6733024691358025}
- {id: 2, label: HEAD, length: 0.06981074914962872, volume: 0.11238825031928479, height: 0.9087301587301587}
- {id: 3, label: LEG_B, length: 0.22926681262450904, volume: 0.17509578544061302,
  height: 0.23902439024390243}
- {id: 4, label: ARM_A, length: 0.20854822278090615, volume: 0.1614303959131545, height: 0.6752380952380954}
- {id: 5, label: LEG_A, length: 0.23198831120876323, volume: 0.1738186462324393, height: 0.256980056980057}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
