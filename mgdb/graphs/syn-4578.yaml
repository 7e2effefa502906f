id: syn-4578
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2175
nodes:
- {id: 0, label: LEG_A, length: 0.25250550425171575, volume: 0.2300629590766002, height: 0.26637308039747065}
- {id: 1, label: LEG_B, length: 0.2528605122926966, volume: 0.22717733473242394, height: 0.2646793134598013}
- {id: 2, label: BODY, length: 0.08459907450180039, volume: 0.18022035676810075, height: 0.6526234567901235}
- {id: 3, label: ARM_A, length: 0.1924978089052706, volume: 0.09540048968170689, height: 0.8668981481481481}
- {id: 4, label: HEAD, length: 0.09269125050390345, volume: 0.15066456803078, height: 0.860648148148148}
- {id: 5, label: ARM_B, length: 0.12484584954461315, volume: 0.11647429171038826,
  height: 0.6701388888888888}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
