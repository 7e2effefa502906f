id: syn-0779
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1859415128889404, volume: 0.10491620111731842, height: 0.8337438423645319}
- {id: 1, label: LEG_B, length: 0.26873232573652917, volume: 0.2443575418994413, height: 0.22857142857142848}
- {id: 2, label: BODY, length: 0.02002025572813752, volume: 0.013296089385474857,
  height: 0.6607142857142857}
- {id: 3, label: HEAD_UPARM, length: 0.08796246848324321, volume: 0.15743016759776535,
  height: 0.7678571428571429}
- {id: 4, label: LOWBODY, length: 0.0866686746302733, volume: 0.17050279329608936,
  height: 0.5595238095238095}
- {id: 5, label: LEG_A, length: 0.25834914312677865, volume: 0.2177653631284916, height: 0.2380952380952381}
- {id: 6, label: ARM_A, length: 0.09232561940609782, volume: 0.09173184357541897,
  height: 0.6155462184873949}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
