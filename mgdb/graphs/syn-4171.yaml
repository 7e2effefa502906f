id: syn-4171
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 960
nodes:
- {id: 0, label: LEG_A, length: 0.22457045773934928, volume: 0.208, height: 0.3193277310924369}
- {id: 1, label: ARM_A, length: 0.15775819761434542, volume: 0.09341935483870968,
  height: 0.8799999999999998}
- {id: 2, label: LEG_B, length: 0.10197930594600536, volume: 0.045935483870967735,
  height: 0.08270676691729324}
- {id: 3, label: BODY, length: 0.11221201191260533, volume: 0.28761290322580646, height: 0.6363636363636364}
- {id: 4, label: LEG_A, length: 0.13577783452232048, volume: 0.13806451612903226,
  height: 0.3506493506493506}
- {id: 5, label: UNLABELED, length: 0.014682366668450826, volume: 0.006709677419354839,
  height: 0.7792207792207791}
- {id: 6, label: HEAD, length: 0.07374688036143535, volume: 0.11277419354838708, height: 0.8766233766233766}
- {id: 7, label: ARM_B, length: 0.1792729452354878, volume: 0.10748387096774194, height: 0.8773448773448773}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
