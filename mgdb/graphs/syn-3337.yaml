id: syn-3337
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1691543797566833, volume: 0.09564236523391118, height: 0.7155183857692817}
- {id: 1, label: BODY, length: 0.012545028170519288, volume: 0.012229874139159344,
  height: 0.7805212620027437}
- {id: 2, label: LOWBODY, length: 0.07417205493084945, volume: 0.19009736404654473,
  height: 0.6604938271604941}
- {id: 3, label: HEAD, length: 0.08279312824740914, volume: 0.12639515554500116, height: 0.9009924957637377}
- {id: 4, label: LEG_B, length: 0.2353838076905666, volume: 0.25249346948468293, height: 0.2914094650205762}
- {id: 5, label: ARM_A, length: 0.14768387189443397, volume: 0.10496319164094038,
  height: 0.7137631458619113}
- {id: 6, label: LEG_A, length: 0.24460981508211407, volume: 0.216753740204227, height: 0.2767489711934157}
- {id: 7, label: UNLABELED, length: 0.017450169891172332, volume: 0.0007124198527665637,
  height: 0.5493827160493827}
- {id: 8, label: UNLABELED, length: 0.016207744336251936, volume: 0.0007124198527665637,
  height: 0.5493827160493827}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
