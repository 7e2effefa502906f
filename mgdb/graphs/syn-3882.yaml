id: syn-3882
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1230
nodes:
- {id: 0, label: LEG_B, length: 0.26413388471469007, volume: 0.21719801854439222,
  height: 0.31388253241800146}
- {id: 1, label: LEG_A, length: 0.1914716512225817, volume: 0.19408103645370253, height: 0.46823956442831216}
- {id: 2, label: LOWBODY, length: 0.1063695773333297, volume: 0.2659723104280452,
  height: 0.826625386996904}
- {id: 3, label: BODY, length: 0.01483468683931629, volume: 0.01143147466023117, height: 0.9415204678362575}
- {id: 4, label: ARM_A, length: 0.1845683886839965, volume: 0.10148609170583005, height: 0.8644888082274652}
- {id: 5, label: ARM_B, length: 0.15789623039730338, volume: 0.09704051822685127,
  height: 0.8070175438596493}
- {id: 6, label: HEAD, length: 0.08072558080878246, volume: 0.11279054998094754, height: 0.9894736842105263}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
