id: syn-4523
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 915
nodes:
- {id: 0, label: ARM_B, length: 0.19444341847754534, volume: 0.09990942028985508,
  height: 0.8005452067242163}
- {id: 1, label: LEG_B, length: 0.2151571295298083, volume: 0.23007246376811596, height: 0.24734371139115394}
- {id: 2, label: BODY, length: 0.01669183320510567, volume: 0.012228260869565218,
  height: 0.7167449139280124}
- {id: 3, label: HEAD, length: 0.09314981740039527, volume: 0.12608695652173912, height: 0.852112676056338}
- {id: 4, label: LOWBODY, length: 0.09051897102231614, volume: 0.19465579710144928,
  height: 0.6056338028169016}
- {id: 5, label: LEG_A, length: 0.2216007936287016, volume: 0.23623188405797105, height: 0.28224247445457046}
- {id: 6, label: ARM_A, length: 0.16843803673612764, volume: 0.10081521739130436,
  height: 0.8431924882629108}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
