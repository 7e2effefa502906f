id: syn-3351
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.027408615912289262, volume: 0.0033325398714591763,
  height: 0.4473684210526316}
- {id: 1, label: ARM_B, length: 0.1328487902286644, volume: 0.07486312782670793, height: 0.6608709273182958}
- {id: 2, label: UNLABELED, length: 0.01653286857554786, volume: 0.00047607712449416806,
  height: 0.4671052631578948}
- {id: 3, label: BODY, length: 0.05782048652312614, volume: 0.027969531064032375,
  height: 0.7553981106612685}
- {id: 4, label: UNLABELED, length: 0.013103562199864385, volume: 0.007319685789097833,
  height: 0.7894736842105263}
- {id: 5, label: LOWBODY, length: 0.07449541178572955, volume: 0.1656153296834087,
  height: 0.6847953216374268}
- {id: 6, label: UNLABELED, length: 0.011962711743548819, volume: 0.005296358009997619,
  height: 0.8011695906432748}
- {id: 7, label: HEAD, length: 0.06444899033392083, volume: 0.11021185432039991, height: 0.9013157894736841}
- {id: 8, label: LEG_B, length: 0.21697413134221774, volume: 0.23595572482742203,
  height: 0.3800125313283208}
- {id: 9, label: ARM_A, length: 0.15187849643518744, volume: 0.09961913830040467,
  height: 0.9494243421052632}
- {id: 10, label: LEG_A, length: 0.23252593491990364, volume: 0.26934063318257556,
  height: 0.2794117647058824}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 8]
- [5, 10]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 10]
