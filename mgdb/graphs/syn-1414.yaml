id: syn-1414
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.01745785575741673, volume: 0.003630496167809601,
  height: 0.47590361445783136}
- {id: 1, label: UNLABELED, length: 0.01611960129849029, volume: 0.0008067769261799113,
  height: 0.47590361445783136}
- {id: 2, label: ARM_B, length: 0.14901559994678215, volume: 0.09506521446819956,
  height: 0.6204819277108434}
- {id: 3, label: LEG_B, length: 0.24054326812497204, volume: 0.2318139034556945, height: 0.21179957926945878}
- {id: 4, label: BODY, length: 0.08086010124338978, volume: 0.2164851418582762, height: 0.542404913772738}
- {id: 5, label: HEAD, length: 0.08344661102913109, volume: 0.11523463762269733, height: 0.7583274273564847}
- {id: 6, label: LEG_A, length: 0.23560183980296542, volume: 0.2437810945273632, height: 0.24434100036509682}
- {id: 7, label: ARM_A, length: 0.17695512279685244, volume: 0.09318273497377975,
  height: 0.8151355421686748}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
