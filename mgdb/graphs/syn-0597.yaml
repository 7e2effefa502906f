id: syn-0597
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.09833482909210066, volume: 0.09446325215681992,
  height: 0.7251141552511415}
- {id: 1, label: BODY, length: 0.06455474645003166, volume: 0.08616359069564267, height: 0.6712328767123287}
- {id: 2, label: UNLABELED, length: 0.01742376582217427, volume: 0.005132685377306979,
  height: 0.7534246575342465}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11425588549722175, volume: 0.19569728076881074,
  height: 0.8835616438356165}
- {id: 4, label: LEG_B, length: 0.3395424448114677, volume: 0.2795675439554439, height: 0.2767682415431926}
- {id: 5, label: ARM_A, length: 0.1021125930352296, volume: 0.10046958610898765, height: 0.7243150684931507}
- {id: 6, label: LEG_A, length: 0.2637757352917744, volume: 0.23850606093698806, height: 0.45787671232876714}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
