id: syn-3831
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2520
nodes:
- {id: 0, label: LOWARM_A, length: 0.09120211081128546, volume: 0.08794343835276607,
  height: 0.583916083916084}
- {id: 1, label: LEG_A, length: 0.26514103602643346, volume: 0.21607541552964524,
  height: 0.2618126554296767}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.14210561989481618, volume: 0.2783428429670057,
  height: 0.8441558441558442}
- {id: 3, label: BODY, length: 0.058166247304751846, volume: 0.0720664847432399, height: 0.6292207792207791}
- {id: 4, label: LOWBODY, length: 0.020873240965866104, volume: 0.01624906970974944,
  height: 0.5503246753246752}
- {id: 5, label: ARM_A, length: 0.10447275442004685, volume: 0.10965021086579012,
  height: 0.6379870129870129}
- {id: 6, label: LEG_A, length: 0.05979302742956316, volume: 0.03485487472091293,
  height: 0.474025974025974}
- {id: 7, label: LEG_B, length: 0.25824596314723697, volume: 0.1848176631108906, height: 0.2430830039525691}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
