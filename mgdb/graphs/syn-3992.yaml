id: syn-3992
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_A, length: 0.2130982044559798, volume: 0.10496183206106868, height: 0.16477272727272732}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.1488302386221237, volume: 0.3169211195928753,
  height: 0.8632428177882723}
- {id: 2, label: LEG_B, length: 0.17229414277317126, volume: 0.09821882951653943,
  height: 0.2212987012987013}
- {id: 3, label: BODY_LEGS, length: 0.14076263219575844, volume: 0.2704834605597964,
  height: 0.4935064935064935}
- {id: 4, label: LOWARM_A, length: 0.14808092713881202, volume: 0.08384223918575062,
  height: 0.6261998870694523}
- {id: 5, label: BODY, length: 0.04467744256775334, volume: 0.037659033078880404,
  height: 0.6693722943722943}
- {id: 6, label: ARM_A, length: 0.13225641224640147, volume: 0.08791348600508904,
  height: 0.6311232627022099}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
