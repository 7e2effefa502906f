id: syn-3152
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.21829671851679672, volume: 0.10493132177437514,
  height: 0.8427083333333334}
- {id: 1, label: BODY_LEGS, length: 0.351753220747711, volume: 0.6644149215642123,
  height: 0.3757692307692308}
- {id: 2, label: HEAD, length: 0.18475235308744356, volume: 0.12849958718006455, height: 0.9290322580645163}
- {id: 3, label: ARM_A, length: 0.24519770764804885, volume: 0.10215416948134805,
  height: 0.8657894736842106}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
