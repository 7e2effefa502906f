id: syn-4563
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.03653136857370911, volume: 0.001251228885512557,
  height: 0.5911764705882353}
- {id: 1, label: UNLABELED, length: 0.03543815452217552, volume: 0.0016980963446241847,
  height: 0.5602941176470588}
- {id: 2, label: ARM_B, length: 0.11752557288950066, volume: 0.10322638305478596,
  height: 0.6950692041522493}
- {id: 3, label: LEG_B, length: 0.19467713916004556, volume: 0.14165698453838593,
  height: 0.2421568627450981}
- {id: 4, label: BODY_LEGS, length: 0.1597482012019302, volume: 0.29591563142371974,
  height: 0.6029411764705882}
- {id: 5, label: BODY, length: 0.038677276635919, volume: 0.04549110733756369, height: 0.8014705882352943}
- {id: 6, label: LEG_A, length: 0.22687617156847756, volume: 0.12744659933863617,
  height: 0.2019896193771627}
- {id: 7, label: HEAD_UPARM, length: 0.08148367941353098, volume: 0.20484404325677005,
  height: 0.9191176470588236}
- {id: 8, label: ARM_A, length: 0.1090424360347114, volume: 0.0784699258200018, height: 0.7352941176470589}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
