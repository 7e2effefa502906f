id: syn-2132
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2715337177472985, volume: 0.24465819810558778, height: 0.2836239103362391}
- {id: 1, label: LEG_A, length: 0.26402205866770495, volume: 0.20757764887289815,
  height: 0.28113325031133246}
- {id: 2, label: LOWBODY, length: 0.01588437095329924, volume: 0.012335707467508627,
  height: 0.5905631659056316}
- {id: 3, label: BODY, length: 0.06871127318595635, volume: 0.1359130626330861, height: 0.6986301369863014}
- {id: 4, label: ARM_A, length: 0.16218257689105492, volume: 0.11058080622659519,
  height: 0.7737823439878235}
- {id: 5, label: LOWARM_A, length: 0.10380564359042625, volume: 0.07959468389749613,
  height: 0.6167237442922374}
- {id: 6, label: HEAD_UPARM, length: 0.11386035896425972, volume: 0.20933989279682796,
  height: 0.8970065956367324}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
