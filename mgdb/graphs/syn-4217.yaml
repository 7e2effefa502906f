id: syn-4217
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 480
nodes:
- {id: 0, label: HEAD, length: 0.08386986107885498, volume: 0.12327877370745649, height: 0.9020833333333333}
- {id: 1, label: ARM_B, length: 0.1698344249772532, volume: 0.09872694206287348, height: 0.7912808641975307}
- {id: 2, label: ARM_A, length: 0.1838170362727149, volume: 0.10119511561444532, height: 0.846064814814815}
- {id: 3, label: BODY, length: 0.09104328662798922, volume: 0.18849051701740713, height: 0.6746961805555557}
- {id: 4, label: LEG_B, length: 0.26030881147439217, volume: 0.2452585087035594, height: 0.27808641975308634}
- {id: 5, label: LEG_A, length: 0.21112657956879552, volume: 0.24305014289425825,
  height: 0.45285087719298256}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
