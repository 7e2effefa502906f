id: syn-3788
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1140
nodes:
- {id: 0, label: ARM_A, length: 0.16624752719970295, volume: 0.09472743521000894,
  height: 0.6968186134852801}
- {id: 1, label: BODY_LEGS, length: 0.1838489119910057, volume: 0.4101876675603217,
  height: 0.6027708850289495}
- {id: 2, label: LEG_A, length: 0.20786379921953418, volume: 0.12166475169156134,
  height: 0.18295218295218293}
- {id: 3, label: HEAD_UPARM, length: 0.09423934148441884, volume: 0.1492403932082216,
  height: 0.9034455128205127}
- {id: 4, label: ARM_B, length: 0.13725743791355774, volume: 0.10123835056810927,
  height: 0.6855769230769231}
- {id: 5, label: LEG_B, length: 0.21054298219178055, volume: 0.1229414017617771, height: 0.19052706552706558}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
