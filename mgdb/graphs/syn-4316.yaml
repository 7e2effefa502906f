id: syn-4316
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 510
nodes:
- {id: 0, label: UNLABELED, length: 0.029785876739806212, volume: 0.0013993130644956112,
  height: 0.4805555555555555}
- {id: 1, label: ARM_B, length: 0.13073503421994143, volume: 0.10214985370817961,
  height: 0.6148148148148147}
- {id: 2, label: BODY, length: 0.019437776006877277, volume: 0.023661111817834878,
  height: 0.7484567901234568}
- {id: 3, label: LEG_B, length: 0.24488336444277964, volume: 0.22045541279735403,
  height: 0.25775462962962964}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.10120812205070022, volume: 0.17758554891235212,
  height: 0.8883442265795206}
- {id: 5, label: LOWBODY, length: 0.08499055810629601, volume: 0.17224271721155068,
  height: 0.6316137566137566}
- {id: 6, label: ARM_A, length: 0.13271383695838423, volume: 0.07747105966162066,
  height: 0.6908670033670035}
- {id: 7, label: LEG_A, length: 0.226459554735409, volume: 0.2240173005978883, height: 0.2574074074074074}
- {id: 8, label: UNLABELED, length: 0.0297858767398062, volume: 0.001017682228724081,
  height: 0.5444444444444445}
edges:
- [0, 1]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
- [6, 8]
