id: syn-1932
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18330720892534585, volume: 0.15167046317388003,
  height: 0.6959541062801933}
- {id: 1, label: LEG_B, length: 0.22331731387717582, volume: 0.1902999240698557, height: 0.23696271522358484}
- {id: 2, label: BODY, length: 0.015410878694496638, volume: 0.013572513287775248,
  height: 0.7665056360708534}
- {id: 3, label: HEAD, length: 0.07407485719628494, volume: 0.11294608959757024, height: 0.891304347826087}
- {id: 4, label: LOWBODY, length: 0.020781095701356157, volume: 0.030087319665907365,
  height: 0.5024154589371981}
- {id: 5, label: LOWBODY, length: 0.08370285675608131, volume: 0.1791002277904328,
  height: 0.6310386473429952}
- {id: 6, label: ARM_A, length: 0.1703388201283181, volume: 0.09785497342444952, height: 0.8235935795543089}
- {id: 7, label: LEG_A, length: 0.22906696872094107, volume: 0.22446848899012908,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
