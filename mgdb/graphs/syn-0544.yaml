id: syn-0544
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1808404133780731, volume: 0.12127496998144306, height: 0.6944867241670895}
- {id: 1, label: LEG_B, length: 0.1465127912672274, volume: 0.07837572317432594, height: 0.3892237442922374}
- {id: 2, label: LEG_A, length: 0.08265023985548321, volume: 0.13142670014190588,
  height: 0.561969993476843}
- {id: 3, label: BODY, length: 0.07908356118984367, volume: 0.17694574828075535, height: 0.679549902152642}
- {id: 4, label: LEG_A, length: 0.2756415364739217, volume: 0.27398755594367424, height: 0.2762091137824993}
- {id: 5, label: HEAD, length: 0.08367844199220892, volume: 0.12323982098024232, height: 0.9027397260273973}
- {id: 6, label: ARM_A, length: 0.15159301584324195, volume: 0.09474948149765308,
  height: 0.715890410958904}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
