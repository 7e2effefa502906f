id: syn-3802
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_A, length: 0.15653088372525537, volume: 0.10178886369362561,
  height: 0.7002531645569621}
- {id: 1, label: LEG_A, length: 0.30389164211545394, volume: 0.2451499118165785, height: 0.26929759245470336}
- {id: 2, label: BODY_ARM, length: 0.08355856022449488, volume: 0.2304106827916352,
  height: 0.6835443037974683}
- {id: 3, label: HEAD_UPARM, length: 0.10303156271676805, volume: 0.1581002771478962,
  height: 0.8924050632911393}
- {id: 4, label: BODY, length: 0.020675579223368098, volume: 0.021289997480473673,
  height: 0.5632911392405062}
- {id: 5, label: LEG_B, length: 0.25564862392759513, volume: 0.17825648778029732,
  height: 0.2727272727272726}
- {id: 6, label: LOWARM_A, length: 0.07666314806706448, volume: 0.06500377928949358,
  height: 0.5558112773302647}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
