id: syn-0532
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20371843136532886, volume: 0.10223304053338977,
  height: 0.5395044413277232}
- {id: 1, label: LEG_B, length: 0.22251155226423053, volume: 0.26256746745687376,
  height: 0.20933977455716593}
- {id: 2, label: BODY, length: 0.07284654270403014, volume: 0.16647264260768332, height: 0.4865424430641822}
- {id: 3, label: HEAD, length: 0.09032312007117695, volume: 0.11323949624298867, height: 0.7164855072463768}
- {id: 4, label: LEG_A, length: 0.22811064990353788, volume: 0.2575933961265742, height: 0.21739130434782614}
- {id: 5, label: ARM_A, length: 0.18248970369169565, volume: 0.0978939570324902, height: 0.7971014492753623}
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
