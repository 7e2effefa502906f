id: syn-4477
topology: BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1455
nodes:
- {id: 0, label: LOWARM_A, length: 0.12162755303654789, volume: 0.09545532793940437,
  height: 0.6504504504504504}
- {id: 1, label: LEG_A, length: 0.2201006414999844, volume: 0.10105009468066792, height: 0.15749678249678256}
- {id: 2, label: BODY, length: 0.021767837548552344, volume: 0.010242726803236357,
  height: 0.6336336336336336}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.19896151469041323, volume: 0.34119469788259593,
  height: 0.8243243243243243}
- {id: 4, label: BODY_LEGS, length: 0.14741088840341235, volume: 0.2680323635737648,
  height: 0.47972972972972966}
- {id: 5, label: LEG_B, length: 0.1971149991509757, volume: 0.10337407471165432, height: 0.16383049716383055}
- {id: 6, label: LOWARM_B, length: 0.09301656567011406, volume: 0.08065071440867617,
  height: 0.6265765765765765}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
