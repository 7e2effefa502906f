id: syn-2760
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1824372629961259, volume: 0.09829106345923587, height: 0.8830589849108367}
- {id: 1, label: LEG_B, length: 0.2602948366503413, volume: 0.263197997169914, height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.08218925330269936, volume: 0.18526178295417436, height: 0.7039457758412009}
- {id: 3, label: HEAD, length: 0.0724121003128794, volume: 0.10972025688472842, height: 0.9127572016460906}
- {id: 4, label: LEG_A, length: 0.2536558092062999, volume: 0.2532926962011538, height: 0.29638028050726467}
- {id: 5, label: ARM_A, length: 0.14901073753165417, volume: 0.0902362033307935, height: 0.7695473251028808}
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
