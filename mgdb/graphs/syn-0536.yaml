id: syn-0536
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1835935203617025, volume: 0.10486220031369034, height: 0.8317200297840655}
- {id: 1, label: LEG_B, length: 0.23218557476451182, volume: 0.22272014340129956,
  height: 0.25316455696202533}
- {id: 2, label: BODY, length: 0.07916840219146475, volume: 0.20703562626036298, height: 0.6020569620253163}
- {id: 3, label: HEAD, length: 0.08174359007874744, volume: 0.12267533049518262, height: 0.8156645569620252}
- {id: 4, label: LEG_A, length: 0.23918955571357686, volume: 0.23829262827694375,
  height: 0.2433192686357242}
- {id: 5, label: ARM_A, length: 0.18411935688999667, volume: 0.10441407125252072,
  height: 0.6586361780318496}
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
