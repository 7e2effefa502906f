id: syn-4674
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.18353640738095992, volume: 0.08810262193402876,
  height: 0.8722069176614631}
- {id: 1, label: HEAD, length: 0.07533466931185494, volume: 0.11354665914857626, height: 0.8632996632996631}
- {id: 2, label: BODY, length: 0.019637807001019563, volume: 0.015365097265294616,
  height: 0.7222222222222221}
- {id: 3, label: LOWBODY, length: 0.09603184138205396, volume: 0.21363123766563294,
  height: 0.5606060606060606}
- {id: 4, label: ARM_B, length: 0.1998914815497577, volume: 0.10769664505215674, height: 0.7416666666666667}
- {id: 5, label: LEG_A, length: 0.21135716948368463, volume: 0.22956019171130532,
  height: 0.19041769041769036}
- {id: 6, label: LEG_B, length: 0.21421062389066914, volume: 0.23209754722300532,
  height: 0.2910685805422647}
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
