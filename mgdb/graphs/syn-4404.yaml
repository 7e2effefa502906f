id: syn-4404
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2010
nodes:
- {id: 0, label: LEG_B, length: 0.26409807786877504, volume: 0.23198054026373063,
  height: 0.2711187214611872}
- {id: 1, label: LOWBODY, length: 0.0658016956338526, volume: 0.12469594162079119,
  height: 0.6643835616438357}
- {id: 2, label: LEG_A, length: 0.26286966266978345, volume: 0.2362053514274741, height: 0.2776069331842326}
- {id: 3, label: BODY, length: 0.03589248295944232, volume: 0.050953783126360265,
  height: 0.7739726027397261}
- {id: 4, label: ARM_A, length: 0.1068670334840955, volume: 0.09576238637818461, height: 0.6748377793799566}
- {id: 5, label: ARM_B, length: 0.07939926013572501, volume: 0.0759185763666624, height: 0.785036880927292}
- {id: 6, label: HEAD, length: 0.07418159562099313, volume: 0.14505184995519138, height: 0.9099804305283758}
- {id: 7, label: LOWBODY, length: 0.051039043312473775, volume: 0.025348866982460635,
  height: 0.7553816046966733}
- {id: 8, label: LOWARM_A, length: 0.05985114831485913, volume: 0.014082703879144795,
  height: 0.6575342465753424}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
