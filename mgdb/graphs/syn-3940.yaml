id: syn-3940
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3090
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3090
nodes:
- {id: 0, label: LOWBODY, length: 0.09407094036509543, volume: 0.2621383968395565,
  height: 0.7927272727272728}
- {id: 1, label: LEG_B, length: 0.22948737758400858, volume: 0.20109596023958198,
  height: 0.31175166297117524}
- {id: 2, label: LEG_A, length: 0.20655398607060793, volume: 0.19867465273352874,
  height: 0.39090909090909093}
- {id: 3, label: ARM_A, length: 0.18423024300309018, volume: 0.0922645597043456, height: 0.8227272727272728}
- {id: 4, label: BODY, length: 0.02363860509818298, volume: 0.01911558557410475, height: 0.9181818181818183}
- {id: 5, label: ARM_A, length: 0.04727721019636597, volume: 0.05581750987638588,
  height: 0.9168831168831169}
- {id: 6, label: HEAD, length: 0.07410223298019497, volume: 0.1320249776984835, height: 0.9922077922077925}
- {id: 7, label: ARM_B, length: 0.11416228389401745, volume: 0.03504524021919205,
  height: 0.7353535353535353}
- {id: 8, label: UNLABELED, length: 0.026477120808436682, volume: 0.0038231171148209505,
  height: 0.8363636363636364}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
