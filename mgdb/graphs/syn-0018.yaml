id: syn-0018
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11859680046950012, volume: 0.10013552175877127,
  height: 0.7133712660028448}
- {id: 1, label: LEG_B, length: 0.2789918339316121, volume: 0.24122873061285952, height: 0.2596319723979298}
- {id: 2, label: LOWBODY, length: 0.033920720673117195, volume: 0.041108266827285043,
  height: 0.6196911196911197}
- {id: 3, label: LOWBODY, length: 0.03101078288483317, volume: 0.04969131154946544,
  height: 0.6013513513513513}
- {id: 4, label: BODY, length: 0.04676580752382254, volume: 0.05315464538473122, height: 0.690690690690691}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.10087721054908737, volume: 0.18807408522812827,
  height: 0.8843843843843843}
- {id: 6, label: LEG_A, length: 0.27947059047023404, volume: 0.2296340912513176, height: 0.2596319723979298}
- {id: 7, label: ARM_A, length: 0.11036625349779361, volume: 0.09697334738744166,
  height: 0.7140825035561875}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
