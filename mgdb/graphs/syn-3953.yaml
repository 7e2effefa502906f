id: syn-3953
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3480
nodes:
- {id: 0, label: ARM_A, length: 0.145994936763249, volume: 0.08739863560303772, height: 0.6117117117117117}
- {id: 1, label: LEG_B, length: 0.24941780047398432, volume: 0.22319474835886216,
  height: 0.2529377203290246}
- {id: 2, label: BODY, length: 0.03359510936648244, volume: 0.05045694426567126, height: 0.6704204204204204}
- {id: 3, label: LOWBODY, length: 0.03527347852714889, volume: 0.045436993178015195,
  height: 0.5945945945945945}
- {id: 4, label: LEG_A, length: 0.06713544579517401, volume: 0.10335950572789292,
  height: 0.49590499590499587}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.12342689578732012, volume: 0.2683743081477668,
  height: 0.8579033579033579}
- {id: 6, label: LOWARM_A, length: 0.09257631953292877, volume: 0.09061655296691981,
  height: 0.5751689189189189}
- {id: 7, label: LEG_B, length: 0.18982442832771299, volume: 0.11288454112498392,
  height: 0.20666120666120663}
- {id: 8, label: LEG_A, length: 0.01904617406413574, volume: 0.010683485648088558,
  height: 0.44594594594594583}
- {id: 9, label: UNLABELED, length: 0.01779924902955275, volume: 0.004633801003990218,
  height: 0.47897897897897906}
- {id: 10, label: UNLABELED, length: 0.025910162332311037, volume: 0.002960483974771528,
  height: 0.47072072072072063}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 7]
- [4, 8]
- [6, 9]
- [6, 10]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
