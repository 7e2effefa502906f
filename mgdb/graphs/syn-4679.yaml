id: syn-4679
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 465
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1324559494841493, volume: 0.32567940706292686,
  height: 0.6236772486772488}
- {id: 1, label: LEG_B, length: 0.21629166432817243, volume: 0.1758465339340212, height: 0.2690058479532163}
- {id: 2, label: ARM_B, length: 0.13767307206196674, volume: 0.09809620694666472,
  height: 0.7587224906065485}
- {id: 3, label: LEG_A, length: 0.2066467432927222, volume: 0.16770818195029794, height: 0.2175925925925926}
- {id: 4, label: ARM_A, length: 0.16881929611450575, volume: 0.10826914692631884,
  height: 0.752469135802469}
- {id: 5, label: HEAD, length: 0.09292595764575912, volume: 0.12105798575788403, height: 0.900871459694989}
- {id: 6, label: UNLABELED, length: 0.024694098710530233, volume: 0.0022525795669234125,
  height: 0.7530864197530864}
- {id: 7, label: UNLABELED, length: 0.0204932183621943, volume: 0.0010899578549629413,
  height: 0.7376543209876543}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [4, 5]
- [6, 7]
