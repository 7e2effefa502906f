id: syn-4680
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_B, length: 0.18093711679809518, volume: 0.11232915717539861,
  height: 0.6231450305524379}
- {id: 1, label: BODY_LEGS, length: 0.1205206587944367, volume: 0.3396924829157175,
  height: 0.5867363089585311}
- {id: 2, label: HEAD, length: 0.09445450801771849, volume: 0.12905751708428245, height: 0.8888888888888888}
- {id: 3, label: UNLABELED, length: 0.012311128947105123, volume: 0.007332004555808655,
  height: 0.7640603566529491}
- {id: 4, label: ARM_A, length: 0.16883027302169848, volume: 0.10528189066059224,
  height: 0.689655172413793}
- {id: 5, label: LEG_B, length: 0.21198710316790612, volume: 0.15190774487471526,
  height: 0.1918096958747365}
- {id: 6, label: LEG_A, length: 0.21095921125303993, volume: 0.15439920273348517,
  height: 0.2158825492158825}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
