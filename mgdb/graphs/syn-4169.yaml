id: syn-4169
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 900
nodes:
- {id: 0, label: ARM_A, length: 0.12387794444796048, volume: 0.07447348388733825,
  height: 0.8371301387797854}
- {id: 1, label: BODY_LEGS, length: 0.1645768960926693, volume: 0.4283176858665314,
  height: 0.6203597397627248}
- {id: 2, label: HEAD, length: 0.07792363811003414, volume: 0.11760974371986807, height: 0.9295828549559891}
- {id: 3, label: UNLABELED, length: 0.014244628425855001, volume: 0.0017761989342806395,
  height: 0.7728026533996682}
- {id: 4, label: UNLABELED, length: 0.047787579780689274, volume: 0.006724181679776707,
  height: 0.7356965174129353}
- {id: 5, label: LEG_A, length: 0.1984163266401057, volume: 0.13587921847246892, height: 0.21817383669885865}
- {id: 6, label: UNLABELED, length: 0.02957097132427948, volume: 0.007231667089571176,
  height: 0.8034825870646766}
- {id: 7, label: ARM_B, length: 0.16022078842875404, volume: 0.1096168485156052, height: 0.8202465931213496}
- {id: 8, label: LEG_B, length: 0.18338122674965257, volume: 0.11837097183455977,
  height: 0.2164179104477611}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 5]
- [1, 7]
- [1, 8]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 7]
- [5, 8]
