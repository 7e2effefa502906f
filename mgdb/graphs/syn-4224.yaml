id: syn-4224
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_B, length: 0.17965095140415674, volume: 0.10336769759450172,
  height: 0.7745098039215687}
- {id: 1, label: LEG_B, length: 0.23893257577493598, volume: 0.24865979381443298,
  height: 0.2654320987654321}
- {id: 2, label: HEAD, length: 0.07769010149424199, volume: 0.11477663230240549, height: 0.8572530864197531}
- {id: 3, label: BODY, length: 0.09132015898303476, volume: 0.21470790378006874, height: 0.636488340192044}
- {id: 4, label: LEG_A, length: 0.22342247898674553, volume: 0.236426116838488, height: 0.310916179337232}
- {id: 5, label: ARM_A, length: 0.18898373335688495, volume: 0.08206185567010309,
  height: 0.8641975308641974}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
