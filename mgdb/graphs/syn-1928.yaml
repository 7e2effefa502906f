id: syn-1928
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.148042816880508, volume: 0.085549687950072, height: 0.7418357487922704}
- {id: 1, label: BODY, length: 0.01761571861056102, volume: 0.0185309649543927, height: 0.7568438003220613}
- {id: 2, label: HEAD, length: 0.07941728067402445, volume: 0.11809889582333172, height: 0.8910024154589372}
- {id: 3, label: LOWBODY, length: 0.08228340599423684, volume: 0.19155064810369657,
  height: 0.6304347826086956}
- {id: 4, label: LEG_B, length: 0.2519205147284753, volume: 0.25693710993759, height: 0.2615436467812605}
- {id: 5, label: ARM_A, length: 0.1820053329848739, volume: 0.1027364378300528, height: 0.8211050724637682}
- {id: 6, label: LEG_A, length: 0.23871493012732048, volume: 0.22659625540086414,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
