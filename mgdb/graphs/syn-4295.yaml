id: syn-4295
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 210
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09895976050751747, volume: 0.17371760973030143,
  height: 0.9185267857142859}
- {id: 1, label: BODY_ARM, length: 0.19415847475452383, volume: 0.13868323638286623,
  height: 0.6969866071428571}
- {id: 2, label: ARM_A, length: 0.10569407232603484, volume: 0.08381808566895822,
  height: 0.732421875}
- {id: 3, label: BODY, length: 0.07471633057754803, volume: 0.13260179799048122, height: 0.7276041666666666}
- {id: 4, label: LEG_B, length: 0.2640291207495959, volume: 0.25780010576414597, height: 0.3514322916666666}
- {id: 5, label: LEG_A, length: 0.26244224108477987, volume: 0.21337916446324695,
  height: 0.3066998106060605}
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
