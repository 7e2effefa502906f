id: syn-4161
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_A, length: 0.1398536273593138, volume: 0.21805237118378182, height: 0.43242521367521364}
- {id: 1, label: LEG_B, length: 0.03752114967534665, volume: 0.010377700012067094,
  height: 0.1346153846153846}
- {id: 2, label: UNLABELED, length: 0.06570989287529072, volume: 0.013394473271388922,
  height: 0.2599067599067599}
- {id: 3, label: ARM_A, length: 0.1548856605468829, volume: 0.0972607698805358, height: 0.7618343195266272}
- {id: 4, label: LEG_B, length: 0.13681611314861505, volume: 0.22746470375286595,
  height: 0.5023076923076921}
- {id: 5, label: LOWBODY, length: 0.06575860852039483, volume: 0.18221310486303852,
  height: 0.7499999999999999}
- {id: 6, label: BODY, length: 0.021290321253375006, volume: 0.01737661397369374,
  height: 0.8749999999999999}
- {id: 7, label: HEAD, length: 0.058253019713951776, volume: 0.09882949197538314,
  height: 0.9631410256410257}
- {id: 8, label: LEG_A, length: 0.07533140061888292, volume: 0.022203451188608666,
  height: 0.1395463510848126}
- {id: 9, label: LEG_A, length: 0.03562563060296939, volume: 0.0166525883914565, height: 0.017399267399267393}
- {id: 10, label: ARM_B, length: 0.16878802018120614, volume: 0.08700374079884156,
  height: 0.7057692307692305}
- {id: 11, label: UNLABELED, length: 0.018685756757947394, volume: 0.0055508627971521665,
  height: 0.2788461538461538}
- {id: 12, label: UNLABELED, length: 0.021480798745823496, volume: 0.0036201279111861954,
  height: 0.31153846153846154}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 8]
- [1, 9]
- [2, 8]
- [2, 11]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 11]
- [4, 12]
- [5, 6]
- [5, 10]
- [6, 7]
- [6, 10]
- [8, 9]
- [8, 11]
- [11, 12]
