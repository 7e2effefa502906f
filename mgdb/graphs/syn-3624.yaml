id: syn-3624
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18071927649030192, volume: 0.11089585534812726,
  height: 0.8213005632360472}
- {id: 1, label: LEG_B, length: 0.22804292266045542, volume: 0.2826699542092286, height: 0.26054974835462635}
- {id: 2, label: BODY, length: 0.04405175791561851, volume: 0.10144417048256428, height: 0.5731922398589064}
- {id: 3, label: HEAD, length: 0.09953016876097459, volume: 0.1324410003522367, height: 0.808688387635756}
- {id: 4, label: LEG_A, length: 0.2364446257651668, volume: 0.2675824820946342, height: 0.255479969765684}
- {id: 5, label: ARM_A, length: 0.2112112484074828, volume: 0.10496653751320888, height: 0.7728937728937733}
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
