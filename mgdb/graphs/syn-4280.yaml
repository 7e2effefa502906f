id: syn-4280
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.12671122398504836, volume: 0.09603501544799176,
  height: 0.6980000000000001}
- {id: 1, label: LEG_B, length: 0.23673072584740282, volume: 0.17327497425334706,
  height: 0.22444444444444445}
- {id: 2, label: BODY, length: 0.03004770334204065, volume: 0.03759011328527291, height: 0.8195555555555556}
- {id: 3, label: LOWBODY, length: 0.13517593048528903, volume: 0.3255664263645726,
  height: 0.6466666666666666}
- {id: 4, label: LEG_A, length: 0.25390022891876385, volume: 0.1607878475798146, height: 0.24649572649572646}
- {id: 5, label: HEAD, length: 0.08229203707534148, volume: 0.12808959835221423, height: 0.9259259259259257}
- {id: 6, label: ARM_A, length: 0.1351421503461139, volume: 0.07865602471678682, height: 0.7729100529100528}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
