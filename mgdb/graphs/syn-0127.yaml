id: syn-0127
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1834213668233046, volume: 0.09949060808659663, height: 0.8504464285714286}
- {id: 1, label: LEG_B, length: 0.2320278205878341, volume: 0.2472142629735753, height: 0.35012210012210027}
- {id: 2, label: BODY, length: 0.08018481036509979, volume: 0.19977714103788602, height: 0.5900297619047619}
- {id: 3, label: HEAD, length: 0.07555069314034558, volume: 0.11270296084049665, height: 0.784920634920635}
- {id: 4, label: LEG_A, length: 0.24820557668667484, volume: 0.2446673034065584, height: 0.23369565217391297}
- {id: 5, label: ARM_A, length: 0.1806097323967411, volume: 0.09614772365488698, height: 0.8504464285714286}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
