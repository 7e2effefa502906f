id: syn-3786
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1110
nodes:
- {id: 0, label: BODY, length: 0.020785375033799052, volume: 0.029150506693356684,
  height: 0.5815295815295816}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2306035210040126, volume: 0.4043538095833854,
  height: 0.7987012987012987}
- {id: 2, label: LEG_A, length: 0.3145327405793067, volume: 0.24271237332666082, height: 0.2804998032270758}
- {id: 3, label: ARM_A, length: 0.12535096983006616, volume: 0.09483297885649943,
  height: 0.6126814362108479}
- {id: 4, label: LEG_B, length: 0.3087273935528155, volume: 0.22895033154009756, height: 0.27959721437982304}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
