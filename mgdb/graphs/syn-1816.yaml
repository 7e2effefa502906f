id: syn-1816
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.23846433140520262, volume: 0.2255729794933655, height: 0.3994298384542287}
- {id: 1, label: ARM_B, length: 0.1686782001929682, volume: 0.09845040363737588, height: 0.6859925788497215}
- {id: 2, label: HEAD, length: 0.0866054285084677, volume: 0.12749373666140856, height: 0.9017857142857142}
- {id: 3, label: BODY, length: 0.08383807204424919, volume: 0.18233274566205807, height: 0.6826298701298701}
- {id: 4, label: LEG_A, length: 0.2642606479765562, volume: 0.26435928365964556, height: 0.2638146167557932}
- {id: 5, label: ARM_A, length: 0.15815331987255604, volume: 0.10179085088614641,
  height: 0.7091836734693878}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
