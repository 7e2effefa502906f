id: syn-4194
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_A, length: 0.14777197941175202, volume: 0.07552620718118036,
  height: 0.8198380566801621}
- {id: 1, label: BODY, length: 0.01973881327495095, volume: 0.03219149814279819, height: 0.769736842105263}
- {id: 2, label: HEAD, length: 0.08909693498747076, volume: 0.12298803136607511, height: 0.894736842105263}
- {id: 3, label: LOWBODY, length: 0.08022454088566783, volume: 0.19741367450818545,
  height: 0.6513157894736842}
- {id: 4, label: ARM_B, length: 0.17714050932934372, volume: 0.09905076351630211,
  height: 0.7667876588021778}
- {id: 5, label: LEG_A, length: 0.23574175298875436, volume: 0.2261659100288898, height: 0.29385964912280704}
- {id: 6, label: LEG_B, length: 0.25028546912206034, volume: 0.246663915256569, height: 0.2763157894736841}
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
