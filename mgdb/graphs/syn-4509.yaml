id: syn-4509
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4335
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4335
nodes:
- {id: 0, label: LOWARM_A, length: 0.10834998458882623, volume: 0.08953264484509016,
  height: 0.6225868725868725}
- {id: 1, label: BODY_LEGS, length: 0.07969154893785821, volume: 0.156135130404341,
  height: 0.5128205128205129}
- {id: 2, label: LEG_A, length: 0.22974592477282876, volume: 0.1448450901452827, height: 0.1916344916344917}
- {id: 3, label: BODY_UPARM, length: 0.1391330652941882, volume: 0.23709084544022407,
  height: 0.7202702702702704}
- {id: 4, label: LEG_B, length: 0.22489521973045715, volume: 0.14029406616488713,
  height: 0.2167974426038942}
- {id: 5, label: HEAD, length: 0.09117897213352688, volume: 0.14904603535795558, height: 0.918918918918919}
- {id: 6, label: ARM_A, length: 0.1270052845423146, volume: 0.08305618764221952, height: 0.7440878378378377}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
