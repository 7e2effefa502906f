id: syn-2711
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18458736006930887, volume: 0.09612789369874389,
  height: 0.7519054878048782}
- {id: 1, label: BODY, length: 0.07068286931550995, volume: 0.12332606664590469, height: 0.6955284552845529}
- {id: 2, label: HEAD_UPARM, length: 0.08278903066926342, volume: 0.1417004048582996,
  height: 0.9017216642754663}
- {id: 3, label: LOWBODY, length: 0.04526174470896385, volume: 0.04785632720855393,
  height: 0.6201219512195122}
- {id: 4, label: LEG_B, length: 0.2854962925738071, volume: 0.29232845427177406, height: 0.28778310104529614}
- {id: 5, label: ARM_A, length: 0.10978967767300371, volume: 0.09675075262119795,
  height: 0.7282229965156792}
- {id: 6, label: LEG_A, length: 0.22139302499014302, volume: 0.20191010069552578,
  height: 0.4527439024390242}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
