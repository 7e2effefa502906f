id: syn-0099
topology: ARM_C+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_C, length: 0.22217632331423776, volume: 0.09931736046044708,
  height: 0.7357954545454546}
- {id: 1, label: LEG_B, length: 0.2913127454066107, volume: 0.2399946459643957, height: 0.2631857937980387}
- {id: 2, label: BODY_ARM, length: 0.10865946954966721, volume: 0.26783563110694686,
  height: 0.6883116883116883}
- {id: 3, label: HEAD_UPARM, length: 0.09076212267844824, volume: 0.16343193682237991,
  height: 0.9025974025974025}
- {id: 4, label: LEG_A, length: 0.2870893390510361, volume: 0.22942042564583057, height: 0.2631857937980387}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
