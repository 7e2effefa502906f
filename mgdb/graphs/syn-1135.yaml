id: syn-1135
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1893909159127922, volume: 0.10772163965681601, height: 0.7356764564275396}
- {id: 1, label: BODY, length: 0.08235495760709953, volume: 0.19256434699714015, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07335118907814181, volume: 0.12245428546667822, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.2525814860615579, volume: 0.2512349423693561, height: 0.2672005824535857}
- {id: 4, label: LEG_A, length: 0.23555719197467923, volume: 0.21821648323078255,
  height: 0.28139788860575166}
- {id: 5, label: ARM_A, length: 0.1667642593657292, volume: 0.10780830227922697, height: 0.6356150283067421}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
