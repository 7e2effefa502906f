id: syn-0020
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.17878965767548363, volume: 0.08957781585916809,
  height: 0.7551351351351351}
- {id: 1, label: LEG_B, length: 0.3064125107302115, volume: 0.24879264682972427, height: 0.2596319723979298}
- {id: 2, label: BODY_ARM, length: 0.11353664435173581, volume: 0.2840006231500234,
  height: 0.6824324324324325}
- {id: 3, label: HEAD_UPARM, length: 0.09432875021804313, volume: 0.14628446798566755,
  height: 0.8986486486486487}
- {id: 4, label: LEG_A, length: 0.30693243702452594, volume: 0.23134444617541672,
  height: 0.2596319723979298}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
