id: syn-0568
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17916166274000184, volume: 0.10164119977362762,
  height: 0.8740063593004771}
- {id: 1, label: LEG_B, length: 0.24459820674505664, volume: 0.24878324844368988,
  height: 0.2722829212190913}
- {id: 2, label: BODY, length: 0.07187830103360285, volume: 0.19196378041878892, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.07711249641120925, volume: 0.11907187323146577, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.24808767033012752, volume: 0.23803056027164687,
  height: 0.271995399654974}
- {id: 5, label: ARM_A, length: 0.17916166274000184, volume: 0.10050933786078099,
  height: 0.8740063593004771}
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
