id: syn-0888
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16379447098275957, volume: 0.08461859107961651,
  height: 0.7657967032967034}
- {id: 1, label: HEAD, length: 0.050483920791332716, volume: 0.10621092121717382,
  height: 0.9134615384615384}
- {id: 2, label: BODY, length: 0.022245051805451495, volume: 0.01200500208420175,
  height: 0.798076923076923}
- {id: 3, label: LOWBODY, length: 0.08329827935943045, volume: 0.058024176740308464,
  height: 0.682051282051282}
- {id: 4, label: UNLABELED, length: 0.01556876806976164, volume: 0.009003751563151313,
  height: 0.7403846153846153}
- {id: 5, label: LOWBODY, length: 0.04737326777524116, volume: 0.08620258441017091,
  height: 0.6346153846153845}
- {id: 6, label: LEG_B, length: 0.2147521965049668, volume: 0.2711963318049187, height: 0.3152834008097165}
- {id: 7, label: ARM_A, length: 0.18517607634910926, volume: 0.1172988745310546, height: 0.8647214854111406}
- {id: 8, label: LEG_A, length: 0.2173079683619469, volume: 0.2554397665694039, height: 0.2915800415800416}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
