id: syn-1699
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.21201431197006948, volume: 0.10841408423678403,
  height: 0.737327188940092}
- {id: 1, label: LEG_B, length: 0.3000591082359699, volume: 0.2618248105152068, height: 0.26785714285714285}
- {id: 2, label: BODY_ARM, length: 0.09086292893314092, volume: 0.21078384342319867,
  height: 0.6753246753246753}
- {id: 3, label: HEAD_UPARM, length: 0.10165453621103088, volume: 0.18286481819054015,
  height: 0.8896103896103894}
- {id: 4, label: LEG_A, length: 0.2954091146497887, volume: 0.23611244363427036, height: 0.26785714285714285}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
