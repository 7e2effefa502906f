id: syn-4389
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1290
nodes:
- {id: 0, label: ARM_A, length: 0.169953697252693, volume: 0.10881971465629052, height: 0.8529914529914528}
- {id: 1, label: HEAD, length: 0.07362459640225939, volume: 0.1079118028534371, height: 0.9166666666666664}
- {id: 2, label: LOWBODY, length: 0.13245221927208603, volume: 0.3450064850843061,
  height: 0.6410256410256412}
- {id: 3, label: BODY, length: 0.021434141498479557, volume: 0.02217898832684825,
  height: 0.8141025641025641}
- {id: 4, label: ARM_B, length: 0.15719587439555768, volume: 0.08080415045395589,
  height: 0.9002849002848999}
- {id: 5, label: LEG_A, length: 0.21870850120615828, volume: 0.1669260700389105, height: 0.23233270794246402}
- {id: 6, label: LEG_B, length: 0.22663096997276616, volume: 0.1683527885862516, height: 0.23846153846153845}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
