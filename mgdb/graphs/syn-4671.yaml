id: syn-4671
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_A, length: 0.16498331500227953, volume: 0.1259127968805388, height: 0.6598552575564068}
- {id: 1, label: HEAD_UPARM, length: 0.10273423191943962, volume: 0.1442750797589507,
  height: 0.8882391163092919}
- {id: 2, label: BODY, length: 0.12735797212874705, volume: 0.2825948245303084, height: 0.6174628735015207}
- {id: 3, label: LEG_A, length: 0.21373448796626124, volume: 0.17795108117688763,
  height: 0.23467341985860501}
- {id: 4, label: LEG_B, length: 0.23758760213473948, volume: 0.18426090038993265,
  height: 0.2128433342903627}
- {id: 5, label: ARM_B, length: 0.15360239084853305, volume: 0.08500531726338177,
  height: 0.6278006401463192}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
