id: syn-3763
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.17347843212163916, volume: 0.10501981505944519,
  height: 0.7525354969574036}
- {id: 1, label: LEG_B, length: 0.22215788792487076, volume: 0.15587846763540295,
  height: 0.2156862745098039}
- {id: 2, label: BODY_LEGS, length: 0.13657732589108645, volume: 0.35812417437252314,
  height: 0.6183473389355741}
- {id: 3, label: HEAD, length: 0.09860703259452798, volume: 0.11030383091149275, height: 0.8960784313725491}
- {id: 4, label: LEG_A, length: 0.20881961735129856, volume: 0.17239101717305153,
  height: 0.2156862745098039}
- {id: 5, label: ARM_A, length: 0.16035970411657707, volume: 0.09828269484808455,
  height: 0.7500000000000001}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
