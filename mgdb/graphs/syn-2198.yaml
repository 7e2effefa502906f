id: syn-2198
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17162425455745725, volume: 0.10834990059642147,
  height: 0.7499208610319723}
- {id: 1, label: UNLABELED, length: 0.023817678649246873, volume: 0.0008411072029362287,
  height: 0.6463675213675213}
- {id: 2, label: LEG_B, length: 0.2425320701518254, volume: 0.25019116072794007, height: 0.2764423076923077}
- {id: 3, label: BODY, length: 0.07572221376471562, volume: 0.15896926135494724, height: 0.6675213675213676}
- {id: 4, label: HEAD, length: 0.09162786451185921, volume: 0.13105979507569965, height: 0.8903133903133903}
- {id: 5, label: LEG_A, length: 0.21769240493708694, volume: 0.24139776724269765,
  height: 0.4682692307692307}
- {id: 6, label: ARM_A, length: 0.17698351342780874, volume: 0.1091910077993577, height: 0.7454212454212453}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
