id: syn-2590
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1378737918150285, volume: 0.08563801388147356, height: 0.8772916666666665}
- {id: 1, label: BODY, length: 0.07972255177053064, volume: 0.20683395621996797, height: 0.7314814814814815}
- {id: 2, label: LEG_B, length: 0.21722871581396003, volume: 0.24741057127602778,
  height: 0.42457482993197276}
- {id: 3, label: HEAD, length: 0.08933686578251808, volume: 0.11639081687132942, height: 0.9418749999999999}
- {id: 4, label: ARM_A, length: 0.16063136515123563, volume: 0.09364655632674854,
  height: 0.8791666666666667}
- {id: 5, label: LEG_A, length: 0.24352614344351783, volume: 0.24666310731446878,
  height: 0.3010620915032679}
- {id: 6, label: UNLABELED, length: 0.012976417037649889, volume: 0.001388147357180993,
  height: 0.915972222222222}
- {id: 7, label: UNLABELED, length: 0.015944172235110073, volume: 0.0012813667912439936,
  height: 0.9203124999999999}
- {id: 8, label: UNLABELED, length: 0.01987462549907131, volume: 0.00042712226374799783,
  height: 0.9177083333333332}
- {id: 9, label: UNLABELED, length: 0.022885351451377937, volume: 0.0003203416978109984,
  height: 0.9276041666666665}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [0, 7]
- [0, 9]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
