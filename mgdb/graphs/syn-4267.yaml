id: syn-4267
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.1845338257118413, volume: 0.09840493954206331, height: 0.7873563218390803}
- {id: 1, label: LEG_B, length: 0.18878238277364506, volume: 0.12040133779264216,
  height: 0.1936026936026936}
- {id: 2, label: HEAD, length: 0.08560631752570595, volume: 0.11705685618729098, height: 0.9094017094017093}
- {id: 3, label: BODY_LEGS, length: 0.18502605049741458, volume: 0.4574221764857217,
  height: 0.6027019575406672}
- {id: 4, label: LEG_A, length: 0.211314835758793, volume: 0.11679958837149473, height: 0.1932141932141932}
- {id: 5, label: ARM_A, length: 0.14473658773260017, volume: 0.08991510162078724,
  height: 0.7129319955406913}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
