id: syn-4086
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 210
nodes:
- {id: 0, label: LOWARM_A, length: 0.07028872330707558, volume: 0.06177004931222424,
  height: 0.5423076923076923}
- {id: 1, label: LEG_A, length: 0.26420453524789245, volume: 0.16986763560861667,
  height: 0.22263914946841773}
- {id: 2, label: LEG_A, length: 0.061505356142815, volume: 0.12405917466908903, height: 0.532051282051282}
- {id: 3, label: BODY_ARM, length: 0.08590383056623467, volume: 0.17389047495458085,
  height: 0.6794871794871794}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.11106448000918459, volume: 0.218271476771347,
  height: 0.8846153846153847}
- {id: 5, label: LEG_B, length: 0.2654689215814701, volume: 0.15455489229172076, height: 0.22660256410256407}
- {id: 6, label: ARM_A, length: 0.1415641531453277, volume: 0.0975862963924215, height: 0.73015873015873}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
