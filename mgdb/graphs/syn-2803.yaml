id: syn-2803
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17169891275801027, volume: 0.0995362881483878, height: 0.882716049382716}
- {id: 1, label: LEG_B, length: 0.25261817309695694, volume: 0.2615119163161868, height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.07653849231584917, volume: 0.19206297853984688, height: 0.7032195594287097}
- {id: 3, label: UNLABELED, length: 0.012408800153321974, volume: 0.007009597756928719,
  height: 0.8148148148148149}
- {id: 4, label: HEAD, length: 0.0679047940975627, volume: 0.10449692656098351, height: 0.9135802469135804}
- {id: 5, label: LEG_A, length: 0.24617494508046256, volume: 0.2546101585247493, height: 0.29638028050726467}
- {id: 6, label: ARM_A, length: 0.17265588249783653, volume: 0.08077213415291708,
  height: 0.6966490299823633}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
