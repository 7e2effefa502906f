id: syn-2423
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18937904467112424, volume: 0.11944509757818011,
  height: 0.8297287390029325}
- {id: 1, label: BODY, length: 0.061153867254070966, volume: 0.12532330119915355,
  height: 0.5924586776859504}
- {id: 2, label: HEAD, length: 0.08266007449826412, volume: 0.13018261619249158, height: 0.7602272727272726}
- {id: 3, label: BODY_LEGS, length: 0.2573924518679458, volume: 0.332079316560859,
  height: 0.2611408199643494}
- {id: 4, label: ARM_A, length: 0.15870891265233705, volume: 0.09514852261148994,
  height: 0.7270698051948055}
- {id: 5, label: LEG_A, length: 0.19178464690320285, volume: 0.19382396739556393,
  height: 0.40845959595959597}
- {id: 6, label: UNLABELED, length: 0.02517740262636476, volume: 0.0012540167724743318,
  height: 0.7272727272727273}
- {id: 7, label: UNLABELED, length: 0.033743599526690225, volume: 0.0027431616897876008,
  height: 0.7224025974025974}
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
- [4, 6]
- [4, 7]
- [6, 7]
