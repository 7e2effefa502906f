id: syn-4528
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_B, length: 0.18814964600879577, volume: 0.10426625777938127,
  height: 0.7509881422924902}
- {id: 1, label: LEG_B, length: 0.215817253603379, volume: 0.2425363037792009, height: 0.26887871853546913}
- {id: 2, label: LOWBODY, length: 0.08956722510261182, volume: 0.20230901055289982,
  height: 0.6304347826086956}
- {id: 3, label: BODY, length: 0.020856173333222087, volume: 0.013890141607287817,
  height: 0.7608695652173914}
- {id: 4, label: HEAD, length: 0.08331228509196799, volume: 0.12437990439253183, height: 0.891304347826087}
- {id: 5, label: LEG_A, length: 0.24135907807941956, volume: 0.21529719491296115,
  height: 0.26012634708286886}
- {id: 6, label: ARM_A, length: 0.16093833878060365, volume: 0.09732118697573736,
  height: 0.8678929765886287}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
