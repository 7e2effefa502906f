id: syn-0948
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16105633206016062, volume: 0.10879731756816376,
  height: 0.7561936936936937}
- {id: 1, label: LEG_B, length: 0.2305690098490166, volume: 0.2345363098914674, height: 0.4111611611611612}
- {id: 2, label: BODY, length: 0.08184386589460148, volume: 0.1777993470396188, height: 0.6759759759759758}
- {id: 3, label: HEAD, length: 0.08720937707257, volume: 0.1205329568516721, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.25246634684930097, volume: 0.25315450454425126,
  height: 0.27187187187187173}
- {id: 5, label: ARM_A, length: 0.18685506827435036, volume: 0.1051795641048266, height: 0.7372372372372372}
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
