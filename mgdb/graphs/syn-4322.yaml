id: syn-4322
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 690
nodes:
- {id: 0, label: LEG_B, length: 0.2565830338460443, volume: 0.23949471513276618, height: 0.2811480756686236}
- {id: 1, label: BODY, length: 0.08094218988482214, volume: 0.1470739881412735, height: 0.6454162276080085}
- {id: 2, label: LEG_A, length: 0.26099634967518076, volume: 0.21822634699664864,
  height: 0.26240487062404866}
- {id: 3, label: ARM_B, length: 0.14248921634563647, volume: 0.11020881670533643,
  height: 0.6393686718284693}
- {id: 4, label: ARM_A, length: 0.142733790761294, volume: 0.09551430781129157, height: 0.644769613947696}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.11625541948702238, volume: 0.18948182521268367,
  height: 0.882420091324201}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
