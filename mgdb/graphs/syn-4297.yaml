id: syn-4297
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 270
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.1056264309417634, volume: 0.21870089051859612,
  height: 0.8935185185185186}
- {id: 1, label: ARM_A, length: 0.17156377992725277, volume: 0.13069669984284965,
  height: 0.6500377928949357}
- {id: 2, label: BODY, length: 0.04793925794250927, volume: 0.07700366684127816, height: 0.7135298563869993}
- {id: 3, label: LOWARM_A, length: 0.11849226197713912, volume: 0.0961236249345207,
  height: 0.6165413533834585}
- {id: 4, label: LEG_A, length: 0.2731822269890881, volume: 0.25811943425877426, height: 0.31782945736434104}
- {id: 5, label: LEG_A, length: 0.21661097968995807, volume: 0.12336301728653745,
  height: 0.2336860670194004}
- {id: 6, label: LEG_B, length: 0.06658506253228925, volume: 0.09599266631744369,
  height: 0.5731922398589064}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
