id: syn-2123
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1325433765283307, volume: 0.08038022813688213, height: 0.6245370370370371}
- {id: 1, label: UNLABELED, length: 0.029374031446963756, volume: 0.0024334600760456274,
  height: 0.47777777777777775}
- {id: 2, label: UNLABELED, length: 0.018105089965142766, volume: 0.0008365019011406844,
  height: 0.49444444444444435}
- {id: 3, label: LOWBODY, length: 0.07220423996890155, volume: 0.18714828897338404,
  height: 0.5499999999999999}
- {id: 4, label: BODY, length: 0.015526980229007125, volume: 0.012395437262357416,
  height: 0.6499999999999999}
- {id: 5, label: HEAD, length: 0.07834453907202221, volume: 0.12250950570342205, height: 0.7444444444444444}
- {id: 6, label: ARM_A, length: 0.2030509424996115, volume: 0.11749049429657794, height: 0.8080246913580247}
- {id: 7, label: LEG_B, length: 0.22918450480337896, volume: 0.24045627376425854,
  height: 0.2134751773049645}
- {id: 8, label: LEG_A, length: 0.22166629548664155, volume: 0.23634980988593157,
  height: 0.2285353535353535}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 6]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [7, 8]
