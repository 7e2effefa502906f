id: syn-3919
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2460
nodes:
- {id: 0, label: LEG_A, length: 0.2712845305790778, volume: 0.24849972722313152, height: 0.2918079967108644}
- {id: 1, label: LEG_B, length: 0.20741263617042202, volume: 0.24740861974904532,
  height: 0.44898257941736197}
- {id: 2, label: LOWBODY, length: 0.07432371990119259, volume: 0.1887615930169122,
  height: 0.7165861513687601}
- {id: 3, label: BODY, length: 0.02146378768424711, volume: 0.028232405891980367,
  height: 0.8188405797101449}
- {id: 4, label: ARM_B, length: 0.17976247790909053, volume: 0.09983633387888709,
  height: 0.7278582930756843}
- {id: 5, label: ARM_A, length: 0.1734444232120139, volume: 0.07637752318603383, height: 0.8045977011494253}
- {id: 6, label: HEAD, length: 0.07230842454395596, volume: 0.11088379705400984, height: 0.9202898550724639}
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
