id: syn-0166
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18076006798877634, volume: 0.09382951653944022,
  height: 0.8685787671232876}
- {id: 1, label: LEG_B, length: 0.23708891093249604, volume: 0.2498409669211196, height: 0.40288022479803315}
- {id: 2, label: BODY, length: 0.08604856655461968, volume: 0.21103689567430026, height: 0.6789383561643836}
- {id: 3, label: HEAD, length: 0.07715355418620007, volume: 0.10925572519083969, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2536195431863716, volume: 0.24522900763358776, height: 0.26891006551518754}
- {id: 5, label: ARM_A, length: 0.16532935715153632, volume: 0.09080788804071246,
  height: 0.8649031648559284}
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
