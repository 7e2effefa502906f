id: syn-3780
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 930
nodes:
- {id: 0, label: UNLABELED, length: 0.04309307659632595, volume: 0.0019675356615838665,
  height: 0.4619883040935673}
- {id: 1, label: LOWARM_A, length: 0.07732816616014535, volume: 0.06640432857845549,
  height: 0.5333333333333333}
- {id: 2, label: LEG_B, length: 0.2652053325007202, volume: 0.19822921790457457, height: 0.26549707602339173}
- {id: 3, label: BODY_ARM, length: 0.09031919903855684, volume: 0.1989670437776685,
  height: 0.6638471177944864}
- {id: 4, label: LEG_A, length: 0.2846684919799723, volume: 0.24200688637481554, height: 0.2774356103023516}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.11551446448260162, volume: 0.220855878012789,
  height: 0.8811172668513388}
- {id: 6, label: ARM_A, length: 0.12387126924167777, volume: 0.07156910969011314,
  height: 0.631809787626962}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
