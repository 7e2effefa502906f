id: syn-4494
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3255
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3255
nodes:
- {id: 0, label: LEG_B, length: 0.2641746262069973, volume: 0.2618643310394137, height: 0.32611832611832603}
- {id: 1, label: LEG_A, length: 0.2281175044786979, volume: 0.2474751988560193, height: 0.43963443963443966}
- {id: 2, label: LOWBODY, length: 0.06531706892199438, volume: 0.14621503262132451,
  height: 0.7391534391534392}
- {id: 3, label: ARM_B, length: 0.16330349341356076, volume: 0.11412994905710964,
  height: 0.7375201288244765}
- {id: 4, label: BODY, length: 0.022419185022096652, volume: 0.021270891053713468,
  height: 0.8412698412698412}
- {id: 5, label: HEAD, length: 0.07502795057071834, volume: 0.13200464742157475, height: 0.9409171075837742}
- {id: 6, label: ARM_A, length: 0.18164017138593472, volume: 0.07703994995084457,
  height: 0.810307662159514}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
