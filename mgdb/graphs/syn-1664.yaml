id: syn-1664
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18572827932420366, volume: 0.09424509140148951,
  height: 0.8290598290598291}
- {id: 1, label: LEG_B, length: 0.20558223560887992, volume: 0.24820582261340554,
  height: 0.4687304565353346}
- {id: 2, label: BODY, length: 0.07211510187133409, volume: 0.17806364251861884, height: 0.6730769230769231}
- {id: 3, label: UNLABELED, length: 0.015662534875090083, volume: 0.008395396073121193,
  height: 0.7834757834757834}
- {id: 4, label: LOWBODY, length: 0.019744384248357984, volume: 0.016249153689911984,
  height: 0.5576923076923076}
- {id: 5, label: HEAD, length: 0.07811676632874265, volume: 0.1075152335815843, height: 0.9033119658119658}
- {id: 6, label: ARM_A, length: 0.1899144008698087, volume: 0.14461746784021665, height: 0.717280982905983}
- {id: 7, label: LEG_A, length: 0.23313629687358298, volume: 0.20270819228165202,
  height: 0.2411858974358974}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
