id: syn-3049
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025093406747377874, volume: 0.0009104704097116842,
  height: 0.9934065934065934}
- {id: 1, label: ARM_B, length: 0.1806995364763406, volume: 0.10257966616084975, height: 0.8318978318978318}
- {id: 2, label: LEG_B, length: 0.20772815296436076, volume: 0.2405159332321699, height: 0.3813186813186813}
- {id: 3, label: BODY, length: 0.07602557728530533, volume: 0.18201820940819421, height: 0.6214896214896215}
- {id: 4, label: HEAD, length: 0.07864498699126078, volume: 0.1167678300455235, height: 0.8235294117647058}
- {id: 5, label: LEG_A, length: 0.2509263236553761, volume: 0.24855842185128982, height: 0.24424631971801777}
- {id: 6, label: ARM_A, length: 0.1808820158799785, volume: 0.10864946889226099, height: 0.6803196803196803}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
