id: syn-3855
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_A, length: 0.21950569743255097, volume: 0.19726354941551538,
  height: 0.2864894795127352}
- {id: 1, label: BODY_LEGS, length: 0.11375759367134827, volume: 0.3126992561105207,
  height: 0.7112044817927171}
- {id: 2, label: LEG_B, length: 0.20472424895050104, volume: 0.16870350690754515,
  height: 0.3453024453024454}
- {id: 3, label: ARM_B, length: 0.16949216672656184, volume: 0.10467587672688629,
  height: 0.7433673469387756}
- {id: 4, label: ARM_A, length: 0.2004953018179869, volume: 0.10175345377258235, height: 0.7874458874458874}
- {id: 5, label: HEAD, length: 0.09202499140105103, volume: 0.11490435706695004, height: 0.9076190476190478}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
