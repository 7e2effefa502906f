id: syn-3937
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3000
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3000
nodes:
- {id: 0, label: LEG_B, length: 0.22169358593195718, volume: 0.22666164090966198,
  height: 0.3854166666666665}
- {id: 1, label: LEG_A, length: 0.25074137959930376, volume: 0.24236713154918957,
  height: 0.3848958333333332}
- {id: 2, label: LOWBODY, length: 0.07663129851938981, volume: 0.18670687272270384,
  height: 0.8445512820512822}
- {id: 3, label: BODY, length: 0.016643816575722104, volume: 0.013066968212086943,
  height: 0.9166666666666666}
- {id: 4, label: ARM_A, length: 0.1755517530609791, volume: 0.09850483729111695, height: 0.7878086419753086}
- {id: 5, label: ARM_B, length: 0.16089809015892167, volume: 0.08920718683251663,
  height: 0.7791666666666667}
- {id: 6, label: HEAD, length: 0.09784007615372635, volume: 0.14348536248272395, height: 0.9718137254901958}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
