id: syn-2519
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020415069559679578, volume: 0.0007815275310834814,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.16607800884657328, volume: 0.10685612788632329,
  height: 0.7826797385620915}
- {id: 2, label: LOWBODY, length: 0.03411907023584936, volume: 0.0755239786856128,
  height: 0.5}
- {id: 3, label: LOWBODY, length: 0.01765236246545042, volume: 0.014493783303730018,
  height: 0.5845588235294118}
- {id: 4, label: LEG_B, length: 0.18368847712242486, volume: 0.27296625222024873,
  height: 0.252262443438914}
- {id: 5, label: HEAD, length: 0.08530496026994179, volume: 0.12369449378330374, height: 0.7639318885448917}
- {id: 6, label: UNLABELED, length: 0.01838575419623902, volume: 0.007460035523978686,
  height: 0.6372549019607843}
- {id: 7, label: LOWARM_A, length: 0.01480260334228785, volume: 0.010515097690941387,
  height: 0.4281045751633987}
- {id: 8, label: LOWBODY, length: 0.07245860459161206, volume: 0.041634103019538196,
  height: 0.5961538461538463}
- {id: 9, label: BODY, length: 0.07278730940569544, volume: 0.0363765541740675, height: 0.6060924369747899}
- {id: 10, label: LEG_A, length: 0.16078301912366463, volume: 0.19509769094138546,
  height: 0.22341057635175285}
- {id: 11, label: LOWARM_B, length: 0.08498264092109188, volume: 0.0630195381882771,
  height: 0.5104166666666666}
- {id: 12, label: ARM_A, length: 0.0685421199194897, volume: 0.05158081705150977,
  height: 0.6708144796380091}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 7]
- [2, 8]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 7]
- [5, 6]
- [6, 8]
- [6, 9]
- [6, 12]
- [7, 10]
- [7, 11]
- [8, 9]
- [8, 12]
- [9, 11]
- [9, 12]
- [10, 11]
- [11, 12]
