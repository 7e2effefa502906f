id: syn-0116
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17881902166414596, volume: 0.10875373251610876,
  height: 0.809324009324009}
- {id: 1, label: LEG_B, length: 0.24288018137763803, volume: 0.23479490806223483,
  height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.07535678145367339, volume: 0.192990727644193, height: 0.6164102564102563}
- {id: 3, label: HEAD, length: 0.08529806005181738, volume: 0.11802608832311803, height: 0.8760180995475112}
- {id: 4, label: LEG_A, length: 0.23882693378857917, volume: 0.23903818953323905,
  height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.17881902166414598, volume: 0.1063963539211064, height: 0.809324009324009}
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
