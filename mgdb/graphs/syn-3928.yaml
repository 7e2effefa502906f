id: syn-3928
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2730
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2730
nodes:
- {id: 0, label: LEG_A, length: 0.2719800109705742, volume: 0.24860300509127034, height: 0.3840638528138528}
- {id: 1, label: LEG_B, length: 0.210808323138049, volume: 0.23792375512231467, height: 0.49072128851540625}
- {id: 2, label: BODY, length: 0.0831277803059687, volume: 0.18142307214702597, height: 0.8364468864468865}
- {id: 3, label: ARM_B, length: 0.1821628637739985, volume: 0.10617161306345461, height: 0.7701530612244898}
- {id: 4, label: ARM_A, length: 0.15731518638796696, volume: 0.10406059853470756,
  height: 0.7764880952380954}
- {id: 5, label: HEAD, length: 0.09460583542344263, volume: 0.12181795604122687, height: 0.9370535714285716}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
