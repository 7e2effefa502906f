id: syn-4633
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4065
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4065
nodes:
- {id: 0, label: ARM_B, length: 0.18077367405407513, volume: 0.08635682158920538,
  height: 0.8340634125990821}
- {id: 1, label: HEAD, length: 0.10902854796409671, volume: 0.11604197901049473, height: 0.7925531914893618}
- {id: 2, label: BODY, length: 0.018339914617254198, volume: 0.030284857571214387,
  height: 0.6560283687943264}
- {id: 3, label: BODY_LEGS, length: 0.1276165530347562, volume: 0.3592203898050974,
  height: 0.4997373259784607}
- {id: 4, label: ARM_A, length: 0.15509476416415427, volume: 0.10892053973013492,
  height: 0.7619537863189202}
- {id: 5, label: UNLABELED, length: 0.015691934507974892, volume: 0.0008245877061469263,
  height: 0.9521276595744682}
- {id: 6, label: UNLABELED, length: 0.012815550101687483, volume: 0.002623688155922038,
  height: 0.9231678486997636}
- {id: 7, label: UNLABELED, length: 0.01846245088222185, volume: 0.001349325337331334,
  height: 0.9521276595744682}
- {id: 8, label: LEG_A, length: 0.18781695258472225, volume: 0.14917541229385306,
  height: 0.1585479656588279}
- {id: 9, label: LEG_B, length: 0.17435965808905696, volume: 0.14520239880059968,
  height: 0.16676516942474384}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 8]
- [3, 9]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
- [8, 9]
