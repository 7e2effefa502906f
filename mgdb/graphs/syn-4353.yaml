id: syn-4353
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_A, length: 0.24641506121760182, volume: 0.2573227484259513, height: 0.24414682539682536}
- {id: 1, label: LOWBODY, length: 0.07866570606678612, volume: 0.19148644949356697,
  height: 0.5994444444444443}
- {id: 2, label: LEG_B, length: 0.24617472823982622, volume: 0.23336983301396116,
  height: 0.2444444444444444}
- {id: 3, label: BODY, length: 0.027662464606026293, volume: 0.03640843142622503,
  height: 0.7133333333333333}
- {id: 4, label: ARM_A, length: 0.1844132557179095, volume: 0.10265535176567207, height: 0.8292968749999998}
- {id: 5, label: ARM_B, length: 0.14051476866012194, volume: 0.06816315357240625,
  height: 0.8543402777777778}
- {id: 6, label: HEAD, length: 0.07615401549172812, volume: 0.11059403230221737, height: 0.8369444444444444}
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
