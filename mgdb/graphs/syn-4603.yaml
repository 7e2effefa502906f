id: syn-4603
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 825
nodes:
- {id: 0, label: LEG_B, length: 0.22271480283390935, volume: 0.21364795918367344,
  height: 0.32327408019842907}
- {id: 1, label: LEG_A, length: 0.22569262666256987, volume: 0.19288548752834467,
  height: 0.3147699757869249}
- {id: 2, label: BODY, length: 0.09136785550463301, volume: 0.231859410430839, height: 0.7627118644067797}
- {id: 3, label: ARM_B, length: 0.15591092435244933, volume: 0.0899234693877551, height: 0.6973365617433414}
- {id: 4, label: ARM_A, length: 0.19829830521347858, volume: 0.11160714285714285,
  height: 0.7098099640472523}
- {id: 5, label: HEAD, length: 0.1060154854329597, volume: 0.16007653061224492, height: 0.9295272078501334}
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
