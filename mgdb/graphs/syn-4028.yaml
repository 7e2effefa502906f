id: syn-4028
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_B, length: 0.1402675928612026, volume: 0.05082032813125249, height: 0.9090909090909091}
- {id: 1, label: HEAD, length: 0.04871716168797245, volume: 0.07909830598906228, height: 0.9146567717996289}
- {id: 2, label: BODY, length: 0.06965256669697692, volume: 0.10657596371882085, height: 0.8299881936245572}
- {id: 3, label: LOWBODY, length: 0.117871522704423, volume: 0.2725090036014406, height: 0.6493506493506493}
- {id: 4, label: ARM_A, length: 0.20958227712104133, volume: 0.1121782046151794, height: 0.6845412651864264}
- {id: 5, label: LEG_A, length: 0.17546935039953837, volume: 0.1844737895158063, height: 0.4410774410774409}
- {id: 6, label: LEG_B, length: 0.23843952852884523, volume: 0.194344404428438, height: 0.26623376623376627}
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
