id: syn-4499
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4155
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4155
nodes:
- {id: 0, label: LEG_B, length: 0.2026132550680371, volume: 0.20525017618040872, height: 0.2468769325912183}
- {id: 1, label: BODY, length: 0.10990653879465434, volume: 0.2606589147286822, height: 0.5850522026992615}
- {id: 2, label: LEG_A, length: 0.21416095279179637, volume: 0.19978858350951373,
  height: 0.2277284119389382}
- {id: 3, label: ARM_B, length: 0.17144601081685512, volume: 0.10412262156448202,
  height: 0.8264235764235764}
- {id: 4, label: ARM_A, length: 0.1936593731102744, volume: 0.0892353770260747, height: 0.8443877551020408}
- {id: 5, label: HEAD, length: 0.10821386941838251, volume: 0.14094432699083861, height: 0.8358585858585859}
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
