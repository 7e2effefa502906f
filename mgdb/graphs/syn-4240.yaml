id: syn-4240
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_A, length: 0.19952761445240308, volume: 0.12000000000000002,
  height: 0.7125066242713303}
- {id: 1, label: HEAD, length: 0.07318971505745463, volume: 0.11455782312925174, height: 0.9185724185724186}
- {id: 2, label: BODY_LEGS, length: 0.24470972315575373, volume: 0.5462585034013606,
  height: 0.4866959983239053}
- {id: 3, label: BODY, length: 0.020523616393548674, volume: 0.037823129251700685,
  height: 0.80518018018018}
- {id: 4, label: ARM_B, length: 0.1650216285362759, volume: 0.08435374149659866, height: 0.7920420420420421}
- {id: 5, label: LEG_B, length: 0.02035933518520733, volume: 0.010748299319727893,
  height: 0.014639639639639641}
- {id: 6, label: UNLABELED, length: 0.029609792461401614, volume: 0.0031292517006802725,
  height: 0.06576576576576576}
- {id: 7, label: LEG_A, length: 0.13171061213710972, volume: 0.05755102040816328,
  height: 0.07760032760032756}
- {id: 8, label: LEG_A, length: 0.06862425991299857, volume: 0.02367346938775511,
  height: 0.1209286209286209}
- {id: 9, label: UNLABELED, length: 0.046723702707846725, volume: 0.001904761904761905,
  height: 0.6418918918918919}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 7]
- [2, 8]
- [3, 4]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
