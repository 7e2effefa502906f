id: syn-3298
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.028090278793536705, volume: 0.001136771568744765,
  height: 0.9900990099009903}
- {id: 1, label: ARM_B, length: 0.1712983564235957, volume: 0.10924973076462846, height: 0.8118811881188119}
- {id: 2, label: LEG_B, length: 0.22657619973791174, volume: 0.2460811295919588, height: 0.2198767046515972}
- {id: 3, label: BODY, length: 0.06866402825528359, volume: 0.17966973794423835, height: 0.5500550055005501}
- {id: 4, label: HEAD, length: 0.07975758354516531, volume: 0.11792509273662799, height: 0.7370737073707371}
- {id: 5, label: LEG_A, length: 0.22622491802737468, volume: 0.23698695704200073,
  height: 0.2198767046515972}
- {id: 6, label: ARM_A, length: 0.1712983564235957, volume: 0.10787363886562164, height: 0.8118811881188118}
- {id: 7, label: UNLABELED, length: 0.02809027879353669, volume: 0.001076941486179251,
  height: 0.9900990099009903}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
