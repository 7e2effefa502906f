id: syn-3880
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1260
nodes:
- {id: 0, label: LEG_B, length: 0.23564099728318436, volume: 0.24242826780021254,
  height: 0.427035965274907}
- {id: 1, label: LEG_A, length: 0.2657568889238285, volume: 0.24495217853347506, height: 0.3499293785310735}
- {id: 2, label: BODY, length: 0.07041691785512746, volume: 0.1706960680127524, height: 0.8243451463790447}
- {id: 3, label: ARM_B, length: 0.1628835319300388, volume: 0.09723698193411265, height: 0.7920469361147328}
- {id: 4, label: ARM_A, length: 0.18287775159275932, volume: 0.11145058448459086,
  height: 0.8753417167851284}
- {id: 5, label: HEAD, length: 0.08242391241506164, volume: 0.13323591923485656, height: 0.9769975786924942}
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
