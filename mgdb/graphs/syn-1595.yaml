id: syn-1595
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16966793061887353, volume: 0.10768002129641956,
  height: 0.7014643363249882}
- {id: 1, label: LEG_B, length: 0.2246899729988775, volume: 0.24158125915080528, height: 0.4222602739726027}
- {id: 2, label: BODY, length: 0.07446515284126101, volume: 0.175961666444829, height: 0.6859852476290832}
- {id: 3, label: HEAD, length: 0.08525074678827814, volume: 0.11806202582190871, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.25601622599572765, volume: 0.2622121655796619, height: 0.27746441042170294}
- {id: 5, label: ARM_A, length: 0.1899099707569821, volume: 0.09450286170637563, height: 0.8601079286010792}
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
