id: syn-4361
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_B, length: 0.227145030676333, volume: 0.19308433416919624, height: 0.23780487804878048}
- {id: 1, label: ARM_B, length: 0.15183233576107305, volume: 0.07232413884123003,
  height: 0.894047619047619}
- {id: 2, label: LEG_A, length: 0.22222208641939328, volume: 0.1924244423914478, height: 0.23244047619047614}
- {id: 3, label: LOWBODY, length: 0.10549046135130062, volume: 0.3204434472746469,
  height: 0.6249999999999998}
- {id: 4, label: BODY, length: 0.023957707646046354, volume: 0.030487000131978352,
  height: 0.7833333333333333}
- {id: 5, label: HEAD, length: 0.07633649017789175, volume: 0.10558268443975187, height: 0.8871794871794869}
- {id: 6, label: ARM_A, length: 0.19301588796796204, volume: 0.0856539527517487, height: 0.855}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
