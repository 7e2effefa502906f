id: syn-4631
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3705
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3705
nodes:
- {id: 0, label: UNLABELED, length: 0.03415654073244998, volume: 0.004310665180230397,
  height: 0.09779825908858165}
- {id: 1, label: LEG_A, length: 0.12036207765427133, volume: 0.058193979933110374,
  height: 0.036140979689366796}
- {id: 2, label: LEG_B, length: 0.09590817616240868, volume: 0.059531772575250844,
  height: 0.18817204301075272}
- {id: 3, label: LEG_A, length: 0.1021185971827862, volume: 0.06480862133036046, height: 0.18298434257687227}
- {id: 4, label: BODY_LEGS, length: 0.1950645028040641, volume: 0.46243032329988853,
  height: 0.4893416336540275}
- {id: 5, label: ARM_B, length: 0.17835459881731902, volume: 0.10635451505016723,
  height: 0.847034339229969}
- {id: 6, label: HEAD, length: 0.09230845774267268, volume: 0.13162393162393163, height: 0.8004778972520908}
- {id: 7, label: ARM_A, length: 0.18172704890402794, volume: 0.11274619100706058,
  height: 0.8341479309221247}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
