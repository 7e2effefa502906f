id: syn-1827
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1757626682953135, volume: 0.1025241204560959, height: 0.8614916286149162}
- {id: 1, label: LEG_B, length: 0.23730042172178886, volume: 0.25387389143358347,
  height: 0.2825342465753425}
- {id: 2, label: BODY, length: 0.06392896165263423, volume: 0.16781990059448396, height: 0.6859852476290832}
- {id: 3, label: HEAD, length: 0.11034273535111412, volume: 0.13020173472371113, height: 0.9225729600952948}
- {id: 4, label: LEG_A, length: 0.23690254468383587, volume: 0.2430562323360296, height: 0.2825342465753425}
- {id: 5, label: ARM_A, length: 0.1757626682953135, volume: 0.1025241204560959, height: 0.8614916286149162}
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
