id: syn-4521
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1995
nodes:
- {id: 0, label: ARM_B, length: 0.18034365900140797, volume: 0.08825012607160868,
  height: 0.8295774647887324}
- {id: 1, label: HEAD, length: 0.06412900614578688, volume: 0.11926374180534546, height: 0.7810499359795132}
- {id: 2, label: BODY, length: 0.01889725341911378, volume: 0.015464783997310473,
  height: 0.7167449139280124}
- {id: 3, label: BODY_LEGS, length: 0.13034085919128927, volume: 0.33938477054967225,
  height: 0.5495193382517326}
- {id: 4, label: LEG_B, length: 0.21467647054485034, volume: 0.15574046058161037,
  height: 0.2098449281547873}
- {id: 5, label: ARM_A, length: 0.18735786298403073, volume: 0.12825684989073796,
  height: 0.8328303152246813}
- {id: 6, label: LEG_A, length: 0.20425488871352118, volume: 0.15363926710371492,
  height: 0.2226490254659269}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
