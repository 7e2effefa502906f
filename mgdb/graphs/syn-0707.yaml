id: syn-0707
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1688080399440465, volume: 0.10409252669039146, height: 0.790741615493623}
- {id: 1, label: BODY, length: 0.07369109380503054, volume: 0.1561387900355872, height: 0.6790606653620351}
- {id: 2, label: HEAD, length: 0.08591358453198836, volume: 0.12844750889679715, height: 0.896404109589041}
- {id: 3, label: LEG_A, length: 0.28137694969070376, volume: 0.29225978647686834,
  height: 0.2821917808219178}
- {id: 4, label: ARM_A, length: 0.17296105612885382, volume: 0.11621441281138789,
  height: 0.6942330458312194}
- {id: 5, label: LEG_A, length: 0.07328286332823357, volume: 0.12099644128113879,
  height: 0.5609413417632595}
- {id: 6, label: LEG_B, length: 0.14396641257114356, volume: 0.08185053380782918,
  height: 0.3953284158763611}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
