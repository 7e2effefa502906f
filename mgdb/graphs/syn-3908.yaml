id: syn-3908
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2010
nodes:
- {id: 0, label: ARM_A, length: 0.20929669208393162, volume: 0.095641806861836, height: 0.8318181818181819}
- {id: 1, label: ARM_B, length: 0.17750301273957794, volume: 0.09723142138031528,
  height: 0.8140151515151515}
- {id: 2, label: BODY_LEGS, length: 0.18957193013695048, volume: 0.47410253013644194,
  height: 0.49442959001782527}
- {id: 3, label: HEAD, length: 0.0936593849406705, volume: 0.121737978540204, height: 0.7890625}
- {id: 4, label: LEG_A, length: 0.1708891724806386, volume: 0.10319247582461254, height: 0.13845350052246602}
- {id: 5, label: LEG_B, length: 0.15907980761823085, volume: 0.10809378725659027,
  height: 0.15355477855477853}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
