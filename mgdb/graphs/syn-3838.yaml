id: syn-3838
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2640
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2640
nodes:
- {id: 0, label: ARM_B, length: 0.10868836397329844, volume: 0.09349385245901638,
  height: 0.6790123456790124}
- {id: 1, label: LEG_B, length: 0.210168659513399, volume: 0.10156249999999999, height: 0.1851851851851852}
- {id: 2, label: BODY, length: 0.026130132315028917, volume: 0.02971311475409836,
  height: 0.77880658436214}
- {id: 3, label: BODY_LEGS, length: 0.2014081214745809, volume: 0.4029200819672131,
  height: 0.5679012345679013}
- {id: 4, label: LEG_A, length: 0.22366745486952685, volume: 0.10591700819672131,
  height: 0.1851851851851852}
- {id: 5, label: HEAD_UPARM, length: 0.1052371705482821, volume: 0.19339139344262296,
  height: 0.9007504236262407}
- {id: 6, label: ARM_A, length: 0.12470009730588381, volume: 0.07300204918032786,
  height: 0.6937787460663277}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
