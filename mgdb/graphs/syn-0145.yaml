id: syn-0145
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.15437647129767082, volume: 0.09646697388632872,
  height: 0.7020547945205481}
- {id: 1, label: LEG_B, length: 0.2262624117529593, volume: 0.22580645161290322, height: 0.43976115208991945}
- {id: 2, label: BODY, length: 0.07750948192848184, volume: 0.18556067588325656, height: 0.6858447488584474}
- {id: 3, label: LEG_A, length: 0.26982263279277324, volume: 0.28095238095238095,
  height: 0.27572136403380937}
- {id: 4, label: HEAD, length: 0.08076776158965496, volume: 0.11182795698924732, height: 0.9031963470319636}
- {id: 5, label: ARM_A, length: 0.19126124063846006, volume: 0.09938556067588326,
  height: 0.684931506849315}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
