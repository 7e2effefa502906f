id: syn-2557
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.1816219504400767, volume: 0.1035091362126246, height: 0.8230392156862745}
- {id: 1, label: LEG_B, length: 0.2518656670009769, volume: 0.25321843853820597, height: 0.2840277777777777}
- {id: 2, label: BODY, length: 0.07283504935155428, volume: 0.1816860465116279, height: 0.7129901960784314}
- {id: 3, label: LEG_A, length: 0.2518656670009769, volume: 0.24221345514950166, height: 0.2840277777777777}
- {id: 4, label: HEAD_UPARM, length: 0.24181166620641525, volume: 0.21937292358803986,
  height: 0.9624131944444444}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
