id: syn-2354
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20044910404369728, volume: 0.09532681260673807,
  height: 0.8332225913621263}
- {id: 1, label: BODY, length: 0.07222583279088829, volume: 0.1544791181493557, height: 0.6046511627906979}
- {id: 2, label: UNLABELED, length: 0.013784512325914404, volume: 0.008927185219686383,
  height: 0.6976744186046512}
- {id: 3, label: HEAD, length: 0.09081382349018875, volume: 0.13546033224654555, height: 0.808139534883721}
- {id: 4, label: LEG_B, length: 0.21273340915754196, volume: 0.23917093619003257,
  height: 0.42412790697674424}
- {id: 5, label: ARM_A, length: 0.16626183554275165, volume: 0.11046421363142368,
  height: 0.7589147286821705}
- {id: 6, label: LEG_A, length: 0.24373148264901756, volume: 0.25617140195621796,
  height: 0.2507267441860465}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
