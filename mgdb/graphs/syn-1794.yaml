id: syn-1794
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.023595367202371324, volume: 0.00044927666457004225,
  height: 0.5095628415300546}
- {id: 1, label: ARM_B, length: 0.1678446734036565, volume: 0.0893162009165244, height: 0.6690836485918453}
- {id: 2, label: LEG_B, length: 0.22944072977992336, volume: 0.26731961541917515,
  height: 0.25229908036785287}
- {id: 3, label: HEAD, length: 0.08288399592258275, volume: 0.10656842483601402, height: 0.8755122950819674}
- {id: 4, label: BODY, length: 0.07061362501724795, volume: 0.17881211249887682, height: 0.5918032786885246}
- {id: 5, label: LEG_A, length: 0.22565386583971583, volume: 0.255368856141612, height: 0.24668227946916474}
- {id: 6, label: ARM_A, length: 0.17637237563213096, volume: 0.10171623685865756,
  height: 0.6722287275565962}
- {id: 7, label: UNLABELED, length: 0.023595367202371327, volume: 0.00044927666457004225,
  height: 0.5095628415300546}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
