id: syn-3140
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23225799542283077, volume: 0.10009010361916203,
  height: 0.7022569444444445}
- {id: 1, label: BODY_LEGS, length: 0.383572229272638, volume: 0.6738248986334283,
  height: 0.3181818181818182}
- {id: 2, label: UNLABELED, length: 0.019399093148680272, volume: 0.007658807628773088,
  height: 0.6678240740740741}
- {id: 3, label: HEAD, length: 0.1064007555095564, volume: 0.11938729538969814, height: 0.7704248366013072}
- {id: 4, label: ARM_A, length: 0.25836992664629455, volume: 0.09903889472893827,
  height: 0.8478973765432096}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
