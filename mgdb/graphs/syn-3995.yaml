id: syn-3995
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_A, length: 0.19287381837650375, volume: 0.0962479608482871, height: 0.19122257053291541}
- {id: 1, label: LEG_B, length: 0.1951178323887158, volume: 0.09173045551512109, height: 0.15835777126099695}
- {id: 2, label: BODY_LEGS, length: 0.1352189368842447, volume: 0.23992972769481738,
  height: 0.4740259740259739}
- {id: 3, label: ARM_A, length: 0.17606355747918973, volume: 0.11657673484753418,
  height: 0.6743970315398886}
- {id: 4, label: BODY_ARM, length: 0.08230679073983398, volume: 0.18634709499309823,
  height: 0.6818181818181819}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.11742456245956932, volume: 0.2095620529552014,
  height: 0.8831168831168832}
- {id: 6, label: LOWARM_A, length: 0.05118126852994452, volume: 0.05245325636842765,
  height: 0.5876623376623376}
- {id: 7, label: UNLABELED, length: 0.04981323314199817, volume: 0.007152716777512861,
  height: 0.5417439703153989}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
