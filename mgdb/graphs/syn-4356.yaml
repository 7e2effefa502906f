id: syn-4356
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_A, length: 0.1574832557139798, volume: 0.085, height: 0.8466947960618846}
- {id: 1, label: BODY, length: 0.08511757125035121, volume: 0.2202702702702703, height: 0.6329113924050632}
- {id: 2, label: UNLABELED, length: 0.012527693492488027, volume: 0.007162162162162162,
  height: 0.7468354430379746}
- {id: 3, label: HEAD, length: 0.08133619813191077, volume: 0.12, height: 0.8481012658227848}
- {id: 4, label: ARM_B, length: 0.1704378200107282, volume: 0.09851351351351352, height: 0.8559580969009166}
- {id: 5, label: LEG_A, length: 0.23450234198242548, volume: 0.23135135135135135,
  height: 0.27305605786618437}
- {id: 6, label: LEG_B, length: 0.2585951194181165, volume: 0.23770270270270272, height: 0.25523120640661323}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
