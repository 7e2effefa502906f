id: syn-3573
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.04532996367807427, volume: 0.0017007835752900443,
  height: 0.8284566838783706}
- {id: 1, label: ARM_B, length: 0.17422650933007378, volume: 0.10435522079815344,
  height: 0.8377753437994403}
- {id: 2, label: LEG_B, length: 0.2089964792072579, volume: 0.22225596792808117, height: 0.45754446356855993}
- {id: 3, label: BODY, length: 0.06942501125597436, volume: 0.14675332563931243, height: 0.6694277108433736}
- {id: 4, label: LEG_A, length: 0.2556711379751558, volume: 0.27856405272429086, height: 0.2780177313025687}
- {id: 5, label: HEAD, length: 0.09423549101096572, volume: 0.13812792322177003, height: 0.8909321496512366}
- {id: 6, label: ARM_A, length: 0.15211540754249836, volume: 0.10824272611310212,
  height: 0.7048192771084337}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
