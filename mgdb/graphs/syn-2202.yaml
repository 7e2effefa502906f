id: syn-2202
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17547316088507756, volume: 0.10726957046878538,
  height: 0.8388888888888889}
- {id: 1, label: LEG_B, length: 0.24833088286997268, volume: 0.24231901562617952,
  height: 0.3498236331569665}
- {id: 2, label: BODY, length: 0.08087374147230755, volume: 0.18623084471955914, height: 0.5835648148148147}
- {id: 3, label: HEAD, length: 0.0824037308944221, volume: 0.12236732845172492, height: 0.777124183006536}
- {id: 4, label: ARM_A, length: 0.17547316088507756, volume: 0.10515588435117385,
  height: 0.8388888888888889}
- {id: 5, label: LEG_A, length: 0.23744532299314247, volume: 0.2366573563825772, height: 0.23412135539795106}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
