id: syn-4674
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 285
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.11147342912619805, volume: 0.21683673469387754,
  height: 0.9010695187165774}
- {id: 1, label: ARM_A, length: 0.21128165712138738, volume: 0.11322028811524609,
  height: 0.6437098255280073}
- {id: 2, label: BODY, length: 0.021161141994019937, volume: 0.03248799519807923,
  height: 0.7765151515151514}
- {id: 3, label: LOWBODY, length: 0.05987091516749031, volume: 0.041566626650660264,
  height: 0.696969696969697}
- {id: 4, label: LOWARM_A, length: 0.0442318226010938, volume: 0.07120348139255703,
  height: 0.7106782106782106}
- {id: 5, label: LEG_A, length: 0.28020469840660844, volume: 0.27528511404561823,
  height: 0.31983096268810557}
- {id: 6, label: LEG_B, length: 0.2717763355832021, volume: 0.24939975990396157, height: 0.34860803153486086}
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
