id: syn-4568
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.02608537126309096, volume: 0.0017624250969333801,
  height: 0.5746268656716419}
- {id: 1, label: UNLABELED, length: 0.03143258035350502, volume: 0.00264363764540007,
  height: 0.5671641791044777}
- {id: 2, label: LOWARM_A, length: 0.07407492320714938, volume: 0.07719421924568204,
  height: 0.6187245590230668}
- {id: 3, label: LEG_B, length: 0.05333676103447245, volume: 0.10407120197391609,
  height: 0.5373134328358209}
- {id: 4, label: LEG_A, length: 0.2567714931600917, volume: 0.1660204441311244, height: 0.20816967792615867}
- {id: 5, label: BODY_ARM, length: 0.09891252027653337, volume: 0.17245329573493123,
  height: 0.6943852167732766}
- {id: 6, label: LEG_A, length: 0.22509033033652168, volume: 0.16566795911173773,
  height: 0.23880597014925373}
- {id: 7, label: HEAD_UPARM, length: 0.09752906644600673, volume: 0.2049700387733521,
  height: 0.90227434257285}
- {id: 8, label: ARM_A, length: 0.13676695392262878, volume: 0.10521677828692279,
  height: 0.6711180937418174}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
