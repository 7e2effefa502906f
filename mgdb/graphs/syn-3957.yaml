id: syn-3957
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3600
nodes:
- {id: 0, label: LEG_B, length: 0.2508199862901405, volume: 0.25034406826314337, height: 0.2394139566395664}
- {id: 1, label: LOWBODY, length: 0.07481791564951294, volume: 0.1962565372969997,
  height: 0.597018970189702}
- {id: 2, label: LEG_A, length: 0.20758245400752967, volume: 0.22846132672722266,
  height: 0.26229674796747965}
- {id: 3, label: ARM_B, length: 0.16627981181032964, volume: 0.07693366363886596,
  height: 0.8124474348191758}
- {id: 4, label: BODY, length: 0.017800916734607715, volume: 0.02711257913570052,
  height: 0.7012195121951219}
- {id: 5, label: HEAD, length: 0.08543334935305379, volume: 0.12097440132122211, height: 0.8231707317073171}
- {id: 6, label: ARM_A, length: 0.19726556615482577, volume: 0.09991742361684557,
  height: 0.8296378418329639}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
