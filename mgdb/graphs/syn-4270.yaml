id: syn-4270
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.13198613445800675, volume: 0.08341784989858012,
  height: 0.6914003044140029}
- {id: 1, label: LEG_B, length: 0.15861287244903252, volume: 0.08164300202839758,
  height: 0.1975923619759236}
- {id: 2, label: BODY, length: 0.06564996590161405, volume: 0.03067951318458418, height: 0.7754946727549467}
- {id: 3, label: BODY_LEGS, length: 0.21869462693210737, volume: 0.46310851926977686,
  height: 0.5684260005372013}
- {id: 4, label: UNLABELED, length: 0.01612229879669493, volume: 0.009761663286004058,
  height: 0.8105022831050228}
- {id: 5, label: HEAD_UPARM, length: 0.09763149942152248, volume: 0.1736815415821501,
  height: 0.9109589041095889}
- {id: 6, label: LEG_A, length: 0.19217640936656358, volume: 0.09013691683569981,
  height: 0.14186742245315698}
- {id: 7, label: ARM_A, length: 0.11912619267445834, volume: 0.0675709939148073, height: 0.7275494672754949}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
