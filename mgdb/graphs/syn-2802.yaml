id: syn-2802
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.24080895179912237, volume: 0.2540563620836892, height: 0.29629629629629634}
- {id: 1, label: ARM_B, length: 0.18329674523939923, volume: 0.10290350128095645,
  height: 0.8181298582533151}
- {id: 2, label: LEG_A, length: 0.25130693071442856, volume: 0.25565755764304016,
  height: 0.28697880270207304}
- {id: 3, label: BODY, length: 0.07495965497105189, volume: 0.19192997438087106, height: 0.6918421689663521}
- {id: 4, label: UNLABELED, length: 0.01385029032353455, volume: 0.008432963279248506,
  height: 0.813443072702332}
- {id: 5, label: HEAD, length: 0.06719997604816544, volume: 0.10461144321093083, height: 0.9135802469135804}
- {id: 6, label: ARM_A, length: 0.16857745090429804, volume: 0.08240819812126388,
  height: 0.7026143790849672}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
