id: syn-0200
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.12197815779481866, volume: 0.10073710073710075,
  height: 0.6709401709401709}
- {id: 1, label: LEG_B, length: 0.28571525435240547, volume: 0.22788697788697793,
  height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.08713104063354209, volume: 0.14373464373464376, height: 0.6087912087912088}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1062430630795092, volume: 0.19072481572481575,
  height: 0.8683760683760682}
- {id: 4, label: LEG_A, length: 0.2809471639331192, volume: 0.23756142506142508, height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.11798532020660543, volume: 0.09935503685503687,
  height: 0.6709401709401709}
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
