id: syn-4307
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_A, length: 0.14662080519421428, volume: 0.08304002085777604,
  height: 0.7061191626409018}
- {id: 1, label: LEG_A, length: 0.24509304449072103, volume: 0.22330856472428628,
  height: 0.2716049382716049}
- {id: 2, label: BODY, length: 0.04055596101382785, volume: 0.09555468648155391, height: 0.6097883597883598}
- {id: 3, label: BODY_UPARM, length: 0.08266744221137316, volume: 0.16751401381827663,
  height: 0.7364672364672364}
- {id: 4, label: HEAD, length: 0.07954344498387429, volume: 0.12540737843827404, height: 0.915954415954416}
- {id: 5, label: LEG_B, length: 0.2644784107529567, volume: 0.21783339851388345, height: 0.25442386831275715}
- {id: 6, label: ARM_B, length: 0.14104089135303266, volume: 0.08734193716594969,
  height: 0.6875}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
