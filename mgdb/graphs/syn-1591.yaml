id: syn-1591
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1744518861959386, volume: 0.10490647872052047, height: 0.7468584656084658}
- {id: 1, label: LEG_B, length: 0.24818603733217248, volume: 0.2522363784223367, height: 0.26842001576044117}
- {id: 2, label: HEAD, length: 0.08553138787133609, volume: 0.11683383030631608, height: 0.9015432098765432}
- {id: 3, label: BODY, length: 0.0699344592347909, volume: 0.18907563025210083, height: 0.6816239316239316}
- {id: 4, label: LEG_A, length: 0.23324959868073047, volume: 0.24898346435348334,
  height: 0.2908249158249158}
- {id: 5, label: ARM_A, length: 0.1886466306850314, volume: 0.0879642179452426, height: 0.8544389978213508}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
