id: syn-3557
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_r+arms_forward+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_r
  left_arm_pose: arms_forward
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027970900251596036, volume: 0.002549471895107442,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.15102105290747814, volume: 0.09615151147262353,
  height: 0.8564447383891829}
- {id: 2, label: UNLABELED, length: 0.01867590454293527, volume: 0.0010319291004006314,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.21460401397082518, volume: 0.24219983003520698,
  height: 0.2505446623093681}
- {id: 4, label: BODY, length: 0.06304489525134568, volume: 0.036542430496540004,
  height: 0.7571176618795668}
- {id: 5, label: LOWBODY, length: 0.06456997242063252, volume: 0.1572174335316256,
  height: 0.6493606701940037}
- {id: 6, label: HEAD, length: 0.08423956229509666, volume: 0.131237100886245, height: 0.8879606423466072}
- {id: 7, label: LEG_A, length: 0.19682072137797182, volume: 0.2395896564283113, height: 0.27858293075684387}
- {id: 8, label: ARM_A, length: 0.160063694240521, volume: 0.09305572417142163, height: 0.8305149220181899}
- {id: 9, label: UNLABELED, length: 0.01898928274159762, volume: 0.00042491198251790697,
  height: 0.8034979423868314}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
