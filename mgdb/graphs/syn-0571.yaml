id: syn-0571
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.21959624475361197, volume: 0.26042571676802784,
  height: 0.2525990903183886}
- {id: 1, label: ARM_B, length: 0.2071524866936501, volume: 0.09155082536924414, height: 0.8467492260061918}
- {id: 2, label: BODY, length: 0.07092396636939685, volume: 0.1841876629018245, height: 0.6056808688387636}
- {id: 3, label: HEAD, length: 0.07878127284429405, volume: 0.10903562119895743, height: 0.8760233918128657}
- {id: 4, label: LEG_A, length: 0.21980751055645595, volume: 0.2646611642050391, height: 0.2581002054686266}
- {id: 5, label: ARM_A, length: 0.20373851878259094, volume: 0.09013900955690704,
  height: 0.8467492260061918}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
