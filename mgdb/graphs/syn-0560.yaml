id: syn-0560
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17991138370321205, volume: 0.09967992684042067,
  height: 0.8571428571428572}
- {id: 1, label: BODY, length: 0.06579396975739041, volume: 0.13831732967535434, height: 0.7012987012987014}
- {id: 2, label: HEAD, length: 0.07727280545169449, volume: 0.1287151348879744, height: 0.8990476190476191}
- {id: 3, label: BODY_LEGS, length: 0.29133754678311247, volume: 0.32224508459076356,
  height: 0.30056022408963584}
- {id: 4, label: ARM_A, length: 0.18366128902529885, volume: 0.10048010973936898,
  height: 0.8571428571428572}
- {id: 5, label: LEG_A, length: 0.20202300527929165, volume: 0.21056241426611796,
  height: 0.4664092664092665}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
