id: syn-2723
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.18069180975731278, volume: 0.09936824071099688,
  height: 0.7696997408931566}
- {id: 1, label: LEG_B, length: 0.31025827639642806, volume: 0.2515258592997109, height: 0.29638028050726467}
- {id: 2, label: BODY_ARM, length: 0.1075510096226128, volume: 0.2458507334832423,
  height: 0.7096479195244627}
- {id: 3, label: HEAD_UPARM, length: 0.08346349916971396, volume: 0.14819573830174537,
  height: 0.9130315500685873}
- {id: 4, label: LEG_A, length: 0.3180354050539324, volume: 0.25505942820430455, height: 0.2816555872111427}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
