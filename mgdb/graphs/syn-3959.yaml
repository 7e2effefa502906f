id: syn-3959
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3660
nodes:
- {id: 0, label: LEG_B, length: 0.2218812419302631, volume: 0.23776602955130813, height: 0.24373821707514123}
- {id: 1, label: LEG_A, length: 0.2539128226329174, volume: 0.2496949979666531, height: 0.2544562128648928}
- {id: 2, label: BODY, length: 0.08307882739065886, volume: 0.1947946319642131, height: 0.6271097046413501}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2579621969367876, volume: 0.21946590755049475,
  height: 0.8615850302696753}
- {id: 4, label: UNLABELED, length: 0.014074671257079997, volume: 0.0062355971262030635,
  height: 0.7454289732770746}
- {id: 5, label: ARM_A, length: 0.16909023985229293, volume: 0.09204283584112782,
  height: 0.8575585624909063}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
