id: syn-3143
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02646850788831344, volume: 0.0025173544892821724,
  height: 0.7842105263157895}
- {id: 1, label: ARM_B, length: 0.15150266358954728, volume: 0.0965748722251888, height: 0.7426146010186758}
- {id: 2, label: UNLABELED, length: 0.018680340767208828, volume: 0.0010679685712106186,
  height: 0.7789473684210526}
- {id: 3, label: LEG_B, length: 0.23399721304291032, volume: 0.24662445648028072,
  height: 0.22764912280701755}
- {id: 4, label: BODY, length: 0.07915436902464891, volume: 0.20291402853001755, height: 0.573879142300195}
- {id: 5, label: HEAD, length: 0.07469339291279226, volume: 0.11495918834388588, height: 0.7678018575851393}
- {id: 6, label: ARM_A, length: 0.18531065221264098, volume: 0.10252498283621939,
  height: 0.8371345029239766}
- {id: 7, label: LEG_A, length: 0.23019286056193797, volume: 0.23281714852391486,
  height: 0.23187756625606568}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
