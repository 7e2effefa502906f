id: syn-3876
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1050
nodes:
- {id: 0, label: BODY_LEGS, length: 0.22846027402828092, volume: 0.16542798564838543,
  height: 0.1681318681318681}
- {id: 1, label: BODY_LEGS, length: 0.24270096741959452, volume: 0.5017939518195798,
  height: 0.6250000000000001}
- {id: 2, label: ARM_A, length: 0.22374602636358815, volume: 0.11378780112762685,
  height: 0.7669871794871794}
- {id: 3, label: ARM_B, length: 0.20467752033073347, volume: 0.09200410046130189,
  height: 0.7647664835164835}
- {id: 4, label: HEAD, length: 0.10041521185780285, volume: 0.12698616094310608, height: 0.9403846153846155}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
