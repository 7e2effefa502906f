id: syn-3833
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2490
nodes:
- {id: 0, label: ARM_B, length: 0.13260952694302758, volume: 0.07544529262086515,
  height: 0.6120634920634921}
- {id: 1, label: LEG_B, length: 0.2214561656743503, volume: 0.13422391857506363, height: 0.19136507936507932}
- {id: 2, label: BODY, length: 0.029349697380853988, volume: 0.03435114503816794,
  height: 0.7200000000000001}
- {id: 3, label: BODY_LEGS, length: 0.13219199534920684, volume: 0.29872773536895675,
  height: 0.5595767195767195}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.12651092427928612, volume: 0.2340966921119593,
  height: 0.8733333333333334}
- {id: 5, label: LEG_A, length: 0.22224165661725476, volume: 0.13027989821882952,
  height: 0.1853086419753086}
- {id: 6, label: ARM_A, length: 0.13564003375602052, volume: 0.09287531806615776,
  height: 0.6736507936507937}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
