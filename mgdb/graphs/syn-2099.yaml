id: syn-2099
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.21225050975181894, volume: 0.11247991430101767,
  height: 0.734394637620444}
- {id: 1, label: BODY_ARM, length: 0.08988201627730576, volume: 0.2013926084627745,
  height: 0.6688311688311689}
- {id: 2, label: LEG_B, length: 0.28971294234982276, volume: 0.25043997245389854,
  height: 0.2683982683982684}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1184415892712296, volume: 0.20560104063049967,
  height: 0.888961038961039}
- {id: 4, label: LEG_A, length: 0.2897129423498228, volume: 0.2300864641518096, height: 0.2683982683982684}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
