id: syn-4342
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.1611739738284443, volume: 0.08344567268805608, height: 0.8533333333333333}
- {id: 1, label: BODY, length: 0.012322397241587499, volume: 0.013750337018064168,
  height: 0.7374999999999999}
- {id: 2, label: HEAD, length: 0.08594716486214699, volume: 0.12227015368023726, height: 0.85}
- {id: 3, label: LOWBODY, length: 0.08011356947062216, volume: 0.2043677541116204,
  height: 0.625}
- {id: 4, label: LEG_B, length: 0.2559594606198056, volume: 0.24764087355082234, height: 0.2583333333333333}
- {id: 5, label: ARM_A, length: 0.16500046397412035, volume: 0.09517390132111082,
  height: 0.8362068965517241}
- {id: 6, label: LEG_A, length: 0.23948297000327315, volume: 0.233351307630089, height: 0.2459239130434782}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
