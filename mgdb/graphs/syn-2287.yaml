id: syn-2287
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.2806046271860013, volume: 0.11165985029709082, height: 0.744089244089244}
- {id: 1, label: BODY_LEGS, length: 0.5419833422107037, volume: 0.6838490624276565,
  height: 0.3528482099910672}
- {id: 2, label: HEAD_UPARM, length: 0.17741203060329516, volume: 0.20449108727525273,
  height: 0.8828890407837776}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
