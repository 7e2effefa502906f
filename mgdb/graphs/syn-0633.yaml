id: syn-0633
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17568811828920128, volume: 0.10465636892769198,
  height: 0.8333333333333333}
- {id: 1, label: LEG_B, length: 0.24601692453312118, volume: 0.24233266174166107,
  height: 0.22857142857142848}
- {id: 2, label: BODY, length: 0.080498124780064, volume: 0.20718603089321694, height: 0.566220238095238}
- {id: 3, label: HEAD, length: 0.08311656585180942, volume: 0.1207745690620103, height: 0.7671130952380951}
- {id: 4, label: LEG_A, length: 0.23651141139652504, volume: 0.21770763375867475,
  height: 0.2380952380952381}
- {id: 5, label: ARM_A, length: 0.17816885514927905, volume: 0.10734273561674502,
  height: 0.7258297258297258}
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
