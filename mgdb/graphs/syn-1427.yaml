id: syn-1427
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16491542965989536, volume: 0.09902554648406636,
  height: 0.6664058424621805}
- {id: 1, label: BODY, length: 0.09474562682479956, volume: 0.23755596523571237, height: 0.634173461823573}
- {id: 2, label: LEG_B, length: 0.24828508115049627, volume: 0.2220173821437977, height: 0.24748490945674043}
- {id: 3, label: HEAD, length: 0.0847364624486971, volume: 0.10956017908875428, height: 0.8869096934548468}
- {id: 4, label: ARM_A, length: 0.16490056780414603, volume: 0.09507505925730839,
  height: 0.6758135016998543}
- {id: 5, label: LEG_A, length: 0.24241683211196563, volume: 0.2367658677903608, height: 0.28553137003841234}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
