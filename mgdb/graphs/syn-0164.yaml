id: syn-0164
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18288609852688453, volume: 0.0940089228808158, height: 0.8685787671232876}
- {id: 1, label: LEG_B, length: 0.25875811402788984, volume: 0.2664117272147865, height: 0.26900933095096274}
- {id: 2, label: BODY, length: 0.07855172034923148, volume: 0.19725940089228808, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.0780610046765021, volume: 0.10946462715105162, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2344691648279079, volume: 0.2418738049713193, height: 0.44661883018047405}
- {id: 5, label: ARM_A, length: 0.1672738975915841, volume: 0.09098151688973868, height: 0.8649031648559284}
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
