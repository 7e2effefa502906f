id: syn-3820
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2100
nodes:
- {id: 0, label: LEG_B, length: 0.19603742237147995, volume: 0.09184177997527812,
  height: 0.16586643387167177}
- {id: 1, label: ARM_A, length: 0.15059605920994446, volume: 0.08121137206427688,
  height: 0.6487341772151899}
- {id: 2, label: BODY_LEGS, length: 0.15812418046172738, volume: 0.34474660074165636,
  height: 0.49383966244725735}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1263855503079979, volume: 0.2372064276885043,
  height: 0.8797468354430379}
- {id: 4, label: BODY, length: 0.05683712158747849, volume: 0.07181705809641532, height: 0.7079231129864041}
- {id: 5, label: LEG_A, length: 0.21562473720670267, volume: 0.0996291718170581, height: 0.14992088607594933}
- {id: 6, label: LOWARM_A, length: 0.09639492885466924, volume: 0.07354758961681088,
  height: 0.6264416315049225}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
