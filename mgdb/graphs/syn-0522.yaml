id: syn-0522
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1798987096236472, volume: 0.10514516309830736, height: 0.8352941176470589}
- {id: 1, label: LEG_B, length: 0.2257335126691375, volume: 0.23573590404663153, height: 0.34668786433492316}
- {id: 2, label: BODY, length: 0.07093450009545565, volume: 0.17453200313866157, height: 0.5826330532212884}
- {id: 3, label: HEAD, length: 0.08537725719171183, volume: 0.12016590068377984, height: 0.7698529411764705}
- {id: 4, label: LEG_A, length: 0.25483336803242684, volume: 0.2586032955946643, height: 0.226115978306216}
- {id: 5, label: ARM_A, length: 0.18322265238762092, volume: 0.10581773343795538,
  height: 0.8352941176470589}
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
