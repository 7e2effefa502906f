id: syn-0940
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17942848450752405, volume: 0.11250780065971293,
  height: 0.8411138411138412}
- {id: 1, label: BODY, length: 0.07891848539266959, volume: 0.1570829990193456, height: 0.6765765765765764}
- {id: 2, label: LEG_B, length: 0.26256712630876056, volume: 0.2769011322100383, height: 0.2846463484761356}
- {id: 3, label: HEAD, length: 0.08660688433863878, volume: 0.12258179548898991, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.21305053494488302, volume: 0.2204689310867433, height: 0.4512802275960172}
- {id: 5, label: ARM_A, length: 0.17942848450752402, volume: 0.11045734153516983,
  height: 0.8411138411138412}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
