id: syn-3836
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2670
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2670
nodes:
- {id: 0, label: LOWARM_A, length: 0.06817503382472552, volume: 0.06137274549098196,
  height: 0.5327635327635327}
- {id: 1, label: LEG_B, length: 0.2734055374701439, volume: 0.1788577154308617, height: 0.2820512820512821}
- {id: 2, label: BODY, length: 0.01924497755615069, volume: 0.014028056112224447,
  height: 0.5655270655270654}
- {id: 3, label: BODY_ARM, length: 0.10121967755145889, volume: 0.25237975951903807,
  height: 0.6918049270990448}
- {id: 4, label: LEG_A, length: 0.2966312955900614, volume: 0.24160821643286573, height: 0.2829605382796872}
- {id: 5, label: HEAD_UPARM, length: 0.10550545503383528, volume: 0.17409819639278556,
  height: 0.8974358974358974}
- {id: 6, label: ARM_A, length: 0.1358180229736243, volume: 0.07765531062124248, height: 0.6904761904761906}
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
