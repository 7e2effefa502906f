id: syn-3801
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1530
nodes:
- {id: 0, label: LEG_A, length: 0.21634832214104038, volume: 0.17918022121014962,
  height: 0.2317149081854964}
- {id: 1, label: ARM_A, length: 0.1944554110162611, volume: 0.10878334417696811, height: 0.7740740740740739}
- {id: 2, label: LOWBODY, length: 0.11655292024999028, volume: 0.3163305139882889,
  height: 0.6405055849500294}
- {id: 3, label: BODY, length: 0.02128735836554576, volume: 0.02225113858165257, height: 0.781305114638448}
- {id: 4, label: HEAD, length: 0.08473109104545994, volume: 0.11281717631750163, height: 0.9043549043549043}
- {id: 5, label: LEG_B, length: 0.20992856392642603, volume: 0.17748861418347428,
  height: 0.23778400248988485}
- {id: 6, label: ARM_B, length: 0.1566963332552765, volume: 0.08314899154196487, height: 0.7623280423280424}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
