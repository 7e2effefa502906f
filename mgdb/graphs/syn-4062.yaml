id: syn-4062
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2310
nodes:
- {id: 0, label: LEG_B, length: 0.21821300408892513, volume: 0.19945167923235094,
  height: 0.22299861973775018}
- {id: 1, label: BODY, length: 0.10401637291487872, volume: 0.23440712816997944, height: 0.549315619967794}
- {id: 2, label: ARM_B, length: 0.1494510614636801, volume: 0.09294037011651816, height: 0.7737520128824475}
- {id: 3, label: LEG_A, length: 0.24472123514055413, volume: 0.2526387936943112, height: 0.23832528180354273}
- {id: 4, label: HEAD, length: 0.07798071764276425, volume: 0.1225496915695682, height: 0.7438858695652174}
- {id: 5, label: ARM_A, length: 0.18233955369013105, volume: 0.09705277587388622,
  height: 0.8054457619675012}
- {id: 6, label: UNLABELED, length: 0.02327805505906683, volume: 0.0009595613433858807,
  height: 0.9882246376811595}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
