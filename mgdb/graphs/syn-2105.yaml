id: syn-2105
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.18427560820286784, volume: 0.12179344189159046,
  height: 0.8118996415770608}
- {id: 1, label: LEG_B, length: 0.2558742945786504, volume: 0.2413562346642873, height: 0.2755555555555556}
- {id: 2, label: BODY, length: 0.07369846148939077, volume: 0.18603613651572606, height: 0.6872222222222222}
- {id: 3, label: HEAD_UPARM, length: 0.2302773411504405, volume: 0.22053684288794703,
  height: 0.9449322493224933}
- {id: 4, label: LEG_A, length: 0.25587429457865046, volume: 0.23027734404044908,
  height: 0.2755555555555556}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
