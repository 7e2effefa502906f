id: syn-4571
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 915
nodes:
- {id: 0, label: UNLABELED, length: 0.02752172091468712, volume: 0.0019486271036315323,
  height: 0.761904761904762}
- {id: 1, label: ARM_A, length: 0.15647871999118693, volume: 0.09247121346324182,
  height: 0.6984126984126983}
- {id: 2, label: ARM_B, length: 0.19552812726934615, volume: 0.11443755535872453,
  height: 0.8185425685425685}
- {id: 3, label: BODY, length: 0.08362959196243679, volume: 0.24526129317980516, height: 0.5476190476190476}
- {id: 4, label: UNLABELED, length: 0.012370731254893108, volume: 0.004605845881310895,
  height: 0.6547619047619047}
- {id: 5, label: HEAD, length: 0.08586276605630819, volume: 0.12568644818423386, height: 0.761904761904762}
- {id: 6, label: LEG_A, length: 0.224099407700567, volume: 0.20434012400354298, height: 0.20570321151716495}
- {id: 7, label: LEG_B, length: 0.21450893485057468, volume: 0.21124889282550932,
  height: 0.2151567944250871}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
