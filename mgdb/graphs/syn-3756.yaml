id: syn-3756
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 210
nodes:
- {id: 0, label: LOWARM_A, length: 0.05723575785666007, volume: 0.033710660529916656,
  height: 0.46428571428571425}
- {id: 1, label: LEG_B, length: 0.23961682719691788, volume: 0.14168428909068292,
  height: 0.23902894491129778}
- {id: 2, label: LEG_A, length: 0.058403769659230005, volume: 0.09329518596840404,
  height: 0.5404383975812547}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.14374527190673195, volume: 0.2618484886179873,
  height: 0.8571428571428572}
- {id: 4, label: BODY_ARM, length: 0.06344059280724729, volume: 0.11991541236472197,
  height: 0.6574074074074074}
- {id: 5, label: LEG_A, length: 0.2951429041890305, volume: 0.2477920139320811, height: 0.28505291005291}
- {id: 6, label: ARM_A, length: 0.14241487638418235, volume: 0.101753949496206, height: 0.6333333333333333}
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
