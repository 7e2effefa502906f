id: syn-3852
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_A, length: 0.2699444595599026, volume: 0.27308262569079395, height: 0.35164179104477605}
- {id: 1, label: LEG_B, length: 0.2245832187738766, volume: 0.2473379161612077, height: 0.428731343283582}
- {id: 2, label: LOWBODY, length: 0.06283466098656967, volume: 0.14233724221593205,
  height: 0.7626865671641789}
- {id: 3, label: ARM_B, length: 0.17349014491532205, volume: 0.10136136945680012,
  height: 0.7308102345415776}
- {id: 4, label: BODY, length: 0.016022431331952504, volume: 0.016713842835961723,
  height: 0.8208955223880597}
- {id: 5, label: HEAD, length: 0.0853824975542248, volume: 0.131149750640248, height: 0.9134328358208954}
- {id: 6, label: ARM_A, length: 0.16774258687815194, volume: 0.08801725299905648,
  height: 0.8001066098081022}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
