id: syn-4277
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_B, length: 0.1332145196100332, volume: 0.09815950920245399, height: 0.6490414347557203}
- {id: 1, label: LEG_A, length: 0.17297281065775408, volume: 0.058921267893660534,
  height: 0.10792655620241824}
- {id: 2, label: LEG_B, length: 0.08591848822039126, volume: 0.09445296523517382,
  height: 0.3639249639249639}
- {id: 3, label: BODY_LEGS, length: 0.1441095957651737, volume: 0.3220858895705522,
  height: 0.6108601543384152}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.10165267451083487, volume: 0.21216768916155418,
  height: 0.8949579831932772}
- {id: 5, label: UNLABELED, length: 0.029045892979714227, volume: 0.003962167689161555,
  height: 0.25216450216450215}
- {id: 6, label: LEG_A, length: 0.11287999650463527, volume: 0.09828732106339469,
  height: 0.34415584415584416}
- {id: 7, label: ARM_A, length: 0.11106464940916268, volume: 0.07694274028629858,
  height: 0.7166780587833219}
- {id: 8, label: UNLABELED, length: 0.026167539360827656, volume: 0.008819018404907975,
  height: 0.03376623376623377}
- {id: 9, label: LEG_B, length: 0.08297383298147314, volume: 0.026201431492842535,
  height: 0.13044733044733048}
edges:
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 5]
- [1, 8]
- [1, 9]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 9]
- [6, 9]
- [8, 9]
