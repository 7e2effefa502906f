id: syn-2528
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.0857914121531819, volume: 0.09715480546635799, height: 0.8089285714285713}
- {id: 1, label: LOWARM_B, length: 0.08472277549172565, volume: 0.05533567321335225,
  height: 0.9661654135338348}
- {id: 2, label: HEAD, length: 0.06975830426269845, volume: 0.020312149951459933,
  height: 0.9219047619047617}
- {id: 3, label: LEG_B, length: 0.18148590660871347, volume: 0.22955716526024939,
  height: 0.2646825396825397}
- {id: 4, label: HEAD, length: 0.08023664613841126, volume: 0.08199537002464341, height: 0.834920634920635}
- {id: 5, label: LOWBODY, length: 0.06619765902405764, volume: 0.14741244119184527,
  height: 0.5866666666666667}
- {id: 6, label: UNLABELED, length: 0.012472462651842587, volume: 0.007990441341199311,
  height: 0.4857142857142857}
- {id: 7, label: UNLABELED, length: 0.01333484251732928, volume: 0.007542379209917107,
  height: 0.7142857142857143}
- {id: 8, label: ARM_A, length: 0.06859721310725427, volume: 0.06377417668583377,
  height: 0.7619047619047621}
- {id: 9, label: LEG_A, length: 0.18023502391504118, volume: 0.17937420655664252,
  height: 0.24065934065934064}
- {id: 10, label: BODY, length: 0.06540105993304537, volume: 0.039578821596594725,
  height: 0.6928571428571428}
- {id: 11, label: LOWARM_A, length: 0.09176669419669897, volume: 0.06997236950190426,
  height: 0.5936507936507935}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 9]
- [6, 11]
- [7, 8]
- [7, 10]
- [8, 10]
- [8, 11]
- [9, 11]
- [10, 11]
