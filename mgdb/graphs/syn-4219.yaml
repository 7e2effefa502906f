id: syn-4219
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.1839810775365089, volume: 0.07918610679108347, height: 0.7257326007326006}
- {id: 1, label: BODY, length: 0.011276933257815315, volume: 0.019699326075686887,
  height: 0.7991452991452991}
- {id: 2, label: HEAD, length: 0.09238331194837204, volume: 0.10432866770347332, height: 0.9038461538461537}
- {id: 3, label: BODY_LEGS, length: 0.18191556855356264, volume: 0.48004147226542254,
  height: 0.5897435897435896}
- {id: 4, label: ARM_B, length: 0.18161196284980013, volume: 0.10316226023846554,
  height: 0.8002958579881655}
- {id: 5, label: LEG_A, length: 0.1547065239515196, volume: 0.10951270088128565, height: 0.22435897435897437}
- {id: 6, label: LEG_B, length: 0.1941246219024215, volume: 0.1040694660445827, height: 0.1923076923076923}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
