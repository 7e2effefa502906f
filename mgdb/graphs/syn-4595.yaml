id: syn-4595
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1905
nodes:
- {id: 0, label: LEG_A, length: 0.2824808767649505, volume: 0.23740480374926776, height: 0.2610441767068273}
- {id: 1, label: ARM_A, length: 0.13795077980461698, volume: 0.12521968365553607,
  height: 0.6865557467967105}
- {id: 2, label: LOWBODY, length: 0.0414107718660576, volume: 0.07637668424135911,
  height: 0.607429718875502}
- {id: 3, label: LEG_B, length: 0.25775391061769687, volume: 0.22393087287639135,
  height: 0.2729250334672022}
- {id: 4, label: BODY, length: 0.04717977581768222, volume: 0.05191857059168132, height: 0.6937751004016064}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.1264217713064955, volume: 0.21463093145869952,
  height: 0.8733114275282952}
- {id: 6, label: ARM_B, length: 0.10680211382250027, volume: 0.07051845342706504,
  height: 0.6406803685329554}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
