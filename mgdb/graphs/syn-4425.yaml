id: syn-4425
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2370
nodes:
- {id: 0, label: LEG_A, length: 0.21723535468636082, volume: 0.15209471766848814,
  height: 0.20085470085470084}
- {id: 1, label: BODY_LEGS, length: 0.12413321224171822, volume: 0.33450429352068695,
  height: 0.6114766081871345}
- {id: 2, label: ARM_A, length: 0.1690831890391343, volume: 0.1029143897996357, height: 0.8787593984962403}
- {id: 3, label: LOWBODY, length: 0.043453951213306766, volume: 0.030184751496226903,
  height: 0.763157894736842}
- {id: 4, label: LEG_B, length: 0.16653100466981824, volume: 0.1470205568566224, height: 0.25014148273910586}
- {id: 5, label: LOWBODY, length: 0.012110268896371222, volume: 0.013531095498308613,
  height: 0.7763157894736842}
- {id: 6, label: BODY, length: 0.02789267859405185, volume: 0.03994275305750715, height: 0.8157894736842105}
- {id: 7, label: HEAD, length: 0.06561728152696879, volume: 0.11124121779859485, height: 0.9210526315789473}
- {id: 8, label: ARM_B, length: 0.17394305913226973, volume: 0.06856622430392922,
  height: 0.8675136116152452}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
