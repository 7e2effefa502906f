id: syn-3967
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3900
nodes:
- {id: 0, label: LEG_B, length: 0.22552889268124518, volume: 0.24535571762763178,
  height: 0.22744153367459596}
- {id: 1, label: LEG_A, length: 0.2411497868000671, volume: 0.2520985275904775, height: 0.23523782180112926}
- {id: 2, label: LOWBODY, length: 0.08110997073434824, volume: 0.194440621989817,
  height: 0.5673525377229081}
- {id: 3, label: ARM_B, length: 0.18600067190375685, volume: 0.08435392871886611,
  height: 0.8130511463844796}
- {id: 4, label: BODY, length: 0.012405030328481201, volume: 0.01183431952662722,
  height: 0.6666666666666666}
- {id: 5, label: HEAD, length: 0.08931148715527733, volume: 0.12137057933122335, height: 0.7777777777777778}
- {id: 6, label: ARM_A, length: 0.16449416039682418, volume: 0.09054630521535709,
  height: 0.7806584362139918}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
