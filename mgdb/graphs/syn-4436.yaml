id: syn-4436
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2970
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2970
nodes:
- {id: 0, label: ARM_B, length: 0.13959423874840118, volume: 0.08892661269260903,
  height: 0.7334839073969507}
- {id: 1, label: LEG_B, length: 0.26916865174294785, volume: 0.2456254896839906, height: 0.2670807453416148}
- {id: 2, label: LOWBODY, length: 0.09017635704074599, volume: 0.1935231130843562,
  height: 0.6628469569646042}
- {id: 3, label: BODY, length: 0.016917954092986243, volume: 0.01540872290415252,
  height: 0.7907647907647908}
- {id: 4, label: HEAD, length: 0.08835307735600835, volume: 0.12300861843823452, height: 0.9025974025974025}
- {id: 5, label: LEG_A, length: 0.2588475462508616, volume: 0.23935753460433531, height: 0.26905702992659497}
- {id: 6, label: ARM_A, length: 0.13694217476804887, volume: 0.09414990859232174,
  height: 0.7241243604879972}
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
