id: syn-4040
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1650
nodes:
- {id: 0, label: ARM_B, length: 0.19532314337393714, volume: 0.1020021645021645, height: 0.8094582185491277}
- {id: 1, label: HEAD, length: 0.08841445836182792, volume: 0.12256493506493507, height: 0.8478114478114478}
- {id: 2, label: BODY, length: 0.07238313635058546, volume: 0.17261904761904762, height: 0.5977633477633477}
- {id: 3, label: UNLABELED, length: 0.015341715185103622, volume: 0.007305194805194806,
  height: 0.7138047138047138}
- {id: 4, label: LEG_B, length: 0.21262398018913106, volume: 0.2573051948051948, height: 0.29854096520763185}
- {id: 5, label: ARM_A, length: 0.15223925720633433, volume: 0.0818452380952381, height: 0.8208080808080807}
- {id: 6, label: LEG_A, length: 0.26367430933308056, volume: 0.25635822510822515,
  height: 0.27697428833792476}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
