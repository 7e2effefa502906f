id: syn-4374
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_A, length: 0.14205187822525062, volume: 0.05996864384635485,
  height: 0.8401898734177216}
- {id: 1, label: BODY, length: 0.03252934545570228, volume: 0.047687483668669976,
  height: 0.8037974683544303}
- {id: 2, label: HEAD, length: 0.07321968448596326, volume: 0.10883198327671807, height: 0.9177215189873417}
- {id: 3, label: LEG_A, length: 0.2330860580415783, volume: 0.18134308858113404, height: 0.2374924653405665}
- {id: 4, label: LOWBODY, length: 0.12089138197869849, volume: 0.3255813953488372,
  height: 0.6265822784810127}
- {id: 5, label: LEG_B, length: 0.217098329800607, volume: 0.16501175855761693, height: 0.22362869198312235}
- {id: 6, label: ARM_B, length: 0.18112332201220013, volume: 0.11157564672066894,
  height: 0.8388952819332566}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
