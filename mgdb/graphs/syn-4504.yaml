id: syn-4504
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3435
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3435
nodes:
- {id: 0, label: LOWARM_A, length: 0.060932334135196886, volume: 0.01620330888623572,
  height: 0.6404938271604937}
- {id: 1, label: BODY, length: 0.07718628677102882, volume: 0.03829097731536756, height: 0.6832451499118166}
- {id: 2, label: ARM_B, length: 0.05552408223997507, volume: 0.046904315196998135,
  height: 0.7315343915343915}
- {id: 3, label: LEG_B, length: 0.08692127285790628, volume: 0.038376257888453016,
  height: 0.09333333333333337}
- {id: 4, label: LEG_A, length: 0.11553299313747661, volume: 0.09568480300187618,
  height: 0.31333333333333335}
- {id: 5, label: LEG_A, length: 0.20566055660124635, volume: 0.15094661436124854,
  height: 0.2701075268817204}
- {id: 6, label: HEAD_UPARM, length: 0.12717286223279745, volume: 0.22514071294559101,
  height: 0.8784962406015037}
- {id: 7, label: BODY_LEGS, length: 0.1343880878807166, volume: 0.26718403547671843,
  height: 0.5745124716553287}
- {id: 8, label: ARM_A, length: 0.13668152414365606, volume: 0.12126897492751154,
  height: 0.6672380952380953}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [1, 8]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
