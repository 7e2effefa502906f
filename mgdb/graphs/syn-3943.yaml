id: syn-3943
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3060
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3060
nodes:
- {id: 0, label: LEG_B, length: 0.23943105170214832, volume: 0.19037419679979842,
  height: 0.3178294573643411}
- {id: 1, label: LOWBODY, length: 0.14638175555728677, volume: 0.3236739322162026,
  height: 0.8253623188405798}
- {id: 2, label: LEG_A, length: 0.21854376809958997, volume: 0.1857124858258788, height: 0.43131313131313126}
- {id: 3, label: ARM_B, length: 0.16123025266713997, volume: 0.08517071941539624,
  height: 0.8228395061728394}
- {id: 4, label: BODY, length: 0.014730009128413562, volume: 0.014489101675696106,
  height: 0.9777777777777776}
- {id: 5, label: ARM_A, length: 0.17218093505542217, volume: 0.1064633992692453, height: 0.8470238095238094}
- {id: 6, label: HEAD, length: 0.04750222778999941, volume: 0.09411616479778254, height: 0.9933333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
