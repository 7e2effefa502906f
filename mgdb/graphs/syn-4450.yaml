id: syn-4450
topology: ARM*2+BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.13222901009916618, volume: 0.11445932539682538,
  height: 0.6161796151104776}
- {id: 1, label: LEG_B, length: 0.24983838955110055, volume: 0.26190476190476186,
  height: 0.27927927927927926}
- {id: 2, label: BODY, length: 0.10262230501950474, volume: 0.16443452380952378, height: 0.8765368852459017}
- {id: 3, label: LOWBODY, length: 0.04112654778160517, volume: 0.07688492063492063,
  height: 0.6377829820452772}
- {id: 4, label: LOWBODY, length: 0.02273270718779372, volume: 0.018601190476190473,
  height: 0.7151639344262295}
- {id: 5, label: ARM_A, length: 0.04211458573856447, volume: 0.06398809523809523,
  height: 0.7366803278688524}
- {id: 6, label: LEG_A, length: 0.07415630621836498, volume: 0.12115575396825397,
  height: 0.49230004967709884}
- {id: 7, label: LOWARM_A, length: 0.11041168681090797, volume: 0.05022321428571429,
  height: 0.5922890103217971}
- {id: 8, label: LEG_B, length: 0.1644108574292037, volume: 0.10999503968253968, height: 0.2055485498108449}
- {id: 9, label: LEG_A, length: 0.029316904610393924, volume: 0.012524801587301586,
  height: 0.4306010928961749}
- {id: 10, label: UNLABELED, length: 0.031040699553394696, volume: 0.005828373015873016,
  height: 0.41092896174863397}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
