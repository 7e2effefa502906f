id: syn-4153
topology: ARM_C+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 630
nodes:
- {id: 0, label: LOWARM_B, length: 0.05782820597310639, volume: 0.016863630327977695,
  height: 0.595890410958904}
- {id: 1, label: LOWARM_A, length: 0.041382347976402396, volume: 0.01912096667109282,
  height: 0.6536203522504892}
- {id: 2, label: ARM_C, length: 0.04403408998097227, volume: 0.05656619306864959,
  height: 0.678082191780822}
- {id: 3, label: BODY, length: 0.08595176144409925, volume: 0.14207940512548137, height: 0.6362252663622526}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.1598351073851694, volume: 0.2848227327048201,
  height: 0.856164383561644}
- {id: 5, label: LEG_B, length: 0.29965646513497796, volume: 0.231443367414686, height: 0.28945316850428776}
- {id: 6, label: LEG_A, length: 0.31131202210527237, volume: 0.24910370468729254,
  height: 0.25633042756330415}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
