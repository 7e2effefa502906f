id: syn-0989
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18031778582820546, volume: 0.10336473755047108,
  height: 0.8533613445378152}
- {id: 1, label: LEG_B, length: 0.24398774843113263, volume: 0.24881112606550024,
  height: 0.2677018633540372}
- {id: 2, label: BODY, length: 0.06657446560410953, volume: 0.16976222521310005, height: 0.6725274725274727}
- {id: 3, label: HEAD, length: 0.0848144658772144, volume: 0.13772992373261556, height: 0.8919642857142858}
- {id: 4, label: LEG_A, length: 0.24084050879556276, volume: 0.2375056078959175, height: 0.2677018633540372}
- {id: 5, label: ARM_A, length: 0.18346502546377527, volume: 0.1028263795423957, height: 0.8537815126050422}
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
