id: syn-4276
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.13938529285869328, volume: 0.10109005969374514,
  height: 0.6739417989417988}
- {id: 1, label: LOWBODY, length: 0.07517186259434794, volume: 0.16221126395016872,
  height: 0.6597222222222222}
- {id: 2, label: BODY, length: 0.03293964167466057, volume: 0.04567869192836751, height: 0.7854938271604939}
- {id: 3, label: LEG_B, length: 0.24100455482668368, volume: 0.23085907085388008,
  height: 0.3059116809116809}
- {id: 4, label: HEAD, length: 0.08147250165851502, volume: 0.1424863742538282, height: 0.915954415954416}
- {id: 5, label: LEG_A, length: 0.280186486254548, volume: 0.22696600051907606, height: 0.261171497584541}
- {id: 6, label: ARM_A, length: 0.1498396601325516, volume: 0.09070853880093434, height: 0.7334104938271606}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
