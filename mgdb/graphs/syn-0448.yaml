id: syn-0448
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2602866347607431, volume: 0.24156761965949242, height: 0.2952380952380953}
- {id: 1, label: BODY, length: 0.051209511905366094, volume: 0.11264589356462149,
  height: 0.65}
- {id: 2, label: LEG_A, length: 0.2456199460619242, volume: 0.21362030195952456, height: 0.29285714285714276}
- {id: 3, label: ARM_B, length: 0.17679693069678828, volume: 0.09744083949030945,
  height: 0.7387755102040816}
- {id: 4, label: BODY_UPARM, length: 0.0523861169070904, volume: 0.10675661205696542,
  height: 0.7714285714285714}
- {id: 5, label: HEAD_UPARM, length: 0.08644947012567125, volume: 0.15162222936074524,
  height: 0.9142857142857144}
- {id: 6, label: ARM_A, length: 0.1272513895424167, volume: 0.07634650390834136, height: 0.6387755102040815}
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
