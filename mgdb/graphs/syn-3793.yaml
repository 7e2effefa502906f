id: syn-3793
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1320
nodes:
- {id: 0, label: ARM_A, length: 0.14593993100503835, volume: 0.12072409488139825,
  height: 0.7066666666666666}
- {id: 1, label: LEG_A, length: 0.29040123680409474, volume: 0.24931335830212237,
  height: 0.2838109602815485}
- {id: 2, label: LOWBODY, length: 0.04479575555483943, volume: 0.08938826466916355,
  height: 0.6474358974358975}
- {id: 3, label: BODY, length: 0.028290702723953162, volume: 0.05368289637952559,
  height: 0.7371794871794871}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.10293762581675941, volume: 0.18776529338327091,
  height: 0.8846153846153847}
- {id: 5, label: LOWBODY, length: 0.02099147021615868, volume: 0.019975031210986267,
  height: 0.5705128205128205}
- {id: 6, label: ARM_B, length: 0.043216286492936594, volume: 0.06629213483146068,
  height: 0.6891025641025641}
- {id: 7, label: LEG_B, length: 0.23485820036003915, volume: 0.17128589263420724,
  height: 0.2765151515151514}
- {id: 8, label: LOWARM_A, length: 0.05960484654754943, volume: 0.04069912609238452,
  height: 0.555128205128205}
- {id: 9, label: UNLABELED, length: 0.028963944478631147, volume: 0.0008739076154806491,
  height: 0.5153846153846154}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [5, 7]
- [5, 8]
- [7, 8]
- [8, 9]
