id: syn-4625
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 465
nodes:
- {id: 0, label: LEG_A, length: 0.24247992743145394, volume: 0.21862586435191997,
  height: 0.26362612612612607}
- {id: 1, label: LOWBODY, length: 0.06714044686249203, volume: 0.1919964690304546,
  height: 0.6148648648648648}
- {id: 2, label: LEG_B, length: 0.22593391380163586, volume: 0.2053847285567162, height: 0.27963489805595054}
- {id: 3, label: BODY, length: 0.03934789850247157, volume: 0.061424157716639685,
  height: 0.7425997425997425}
- {id: 4, label: ARM_B, length: 0.15070934697623664, volume: 0.0975430336913344, height: 0.7538738738738738}
- {id: 5, label: ARM_A, length: 0.1771002183069395, volume: 0.08525820214800646, height: 0.7473382473382473}
- {id: 6, label: HEAD, length: 0.09728824811877027, volume: 0.13976754450492862, height: 0.8918918918918918}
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
