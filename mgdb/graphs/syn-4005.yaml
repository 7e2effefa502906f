id: syn-4005
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_A, length: 0.22855520005482516, volume: 0.19355715644963978,
  height: 0.22816764132553602}
- {id: 1, label: LOWBODY, length: 0.11810990770251786, volume: 0.29305423406279735,
  height: 0.6574770258980783}
- {id: 2, label: LEG_B, length: 0.20579482713900557, volume: 0.19328530651080603,
  height: 0.37192982456140344}
- {id: 3, label: ARM_A, length: 0.18209441995118783, volume: 0.11730324860676906,
  height: 0.7597623089983022}
- {id: 4, label: BODY, length: 0.020136124329609977, volume: 0.017806170993611526,
  height: 0.8092105263157895}
- {id: 5, label: HEAD, length: 0.0790476172436573, volume: 0.10207965203207829, height: 0.9144736842105262}
- {id: 6, label: ARM_B, length: 0.1662619035791963, volume: 0.08291423134429794, height: 0.8269980506822613}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
