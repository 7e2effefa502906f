id: syn-2045
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r+hand_on_belly_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.22836921646660563, volume: 0.11110017713048614,
  height: 0.8318082788671025}
- {id: 1, label: LEG_B, length: 0.2736694337997501, volume: 0.24227514268844716, height: 0.4143222506393862}
- {id: 2, label: HEAD_UPARM, length: 0.09169230178428811, volume: 0.17102932493603623,
  height: 0.817156862745098}
- {id: 3, label: ARM_A, length: 0.1007132808582535, volume: 0.21718165715410354, height: 0.623760092272203}
- {id: 4, label: LEG_A, length: 0.30555576709110266, volume: 0.258413698090927, height: 0.23898500576701268}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
