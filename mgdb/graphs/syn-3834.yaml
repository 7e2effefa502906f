id: syn-3834
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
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
- {id: 0, label: ARM_B, length: 0.13364740101075687, volume: 0.11133732026975442,
  height: 0.6930555555555554}
- {id: 1, label: LEG_B, length: 0.20094525088204812, volume: 0.0975951138821733, height: 0.171875}
- {id: 2, label: BODY_LEGS, length: 0.19685681652143225, volume: 0.4285532510497519,
  height: 0.5628787878787879}
- {id: 3, label: HEAD_UPARM, length: 0.11280151995167614, volume: 0.1713958518895534,
  height: 0.8930555555555555}
- {id: 4, label: LEG_A, length: 0.21278249764887186, volume: 0.10255757729991094,
  height: 0.16590909090909092}
- {id: 5, label: ARM_A, length: 0.14296651398521487, volume: 0.08856088560885608,
  height: 0.7012499999999999}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
