id: syn-4413
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2280
nodes:
- {id: 0, label: LEG_A, length: 0.23714067472665695, volume: 0.23303287380699894,
  height: 0.2776412776412776}
- {id: 1, label: LEG_B, length: 0.2587364194115419, volume: 0.23820254506892893, height: 0.2664512338425381}
- {id: 2, label: ARM_A, length: 0.13860853775171586, volume: 0.08059384941675504,
  height: 0.8952702702702703}
- {id: 3, label: LOWBODY, length: 0.0909570625886142, volume: 0.19962884411452808,
  height: 0.6824324324324325}
- {id: 4, label: UNLABELED, length: 0.01378715910638664, volume: 0.00676033934252386,
  height: 0.8108108108108107}
- {id: 5, label: HEAD, length: 0.07588482693984233, volume: 0.11837221633085895, height: 0.9054054054054054}
- {id: 6, label: BODY, length: 0.014961331939340244, volume: 0.019220572640509016,
  height: 0.7939189189189189}
- {id: 7, label: ARM_B, length: 0.13818620972623086, volume: 0.06177094379639448,
  height: 0.7747747747747746}
- {id: 8, label: ARM_A, length: 0.03173777780967108, volume: 0.042417815482502653,
  height: 0.7953667953667954}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
