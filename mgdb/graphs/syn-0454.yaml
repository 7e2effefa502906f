id: syn-0454
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13144656007958436, volume: 0.09467063886130421,
  height: 0.8741660915573961}
- {id: 1, label: LEG_B, length: 0.24781127730670172, volume: 0.24307624406929274,
  height: 0.4186795491143317}
- {id: 2, label: LOWBODY, length: 0.06867996018557732, volume: 0.16330133509875316,
  height: 0.7101449275362319}
- {id: 3, label: BODY, length: 0.017875704102643872, volume: 0.014454374931038287,
  height: 0.8244766505636072}
- {id: 4, label: HEAD, length: 0.1279938073089382, volume: 0.15226746110559417, height: 0.9395085066162571}
- {id: 5, label: LEG_A, length: 0.24438590818161726, volume: 0.24340726028908752,
  height: 0.3044601730142679}
- {id: 6, label: ARM_A, length: 0.1618067828349372, volume: 0.08882268564492994, height: 0.8790604697651173}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
