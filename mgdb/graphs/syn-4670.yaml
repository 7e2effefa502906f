id: syn-4670
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_A, length: 0.15020490053199004, volume: 0.12401546613203493,
  height: 0.7156767283349563}
- {id: 1, label: LOWBODY, length: 0.039573310885530705, volume: 0.09036230846341115,
  height: 0.5569620253164556}
- {id: 2, label: BODY, length: 0.0626424585472803, volume: 0.10346555921523701, height: 0.6907775768535261}
- {id: 3, label: UNLABELED, length: 0.03085336841727416, volume: 0.0012888443362451668,
  height: 0.5421940928270041}
- {id: 4, label: HEAD, length: 0.08108449619059367, volume: 0.14542460260632964, height: 0.8979895755770662}
- {id: 5, label: ARM_B, length: 0.11586415571651557, volume: 0.0914363454102821, height: 0.6967779056386649}
- {id: 6, label: LEG_A, length: 0.22384483832029614, volume: 0.19110697407990834,
  height: 0.24913693901035666}
- {id: 7, label: LEG_B, length: 0.21651260397847089, volume: 0.19017614205928682,
  height: 0.2920023014959724}
- {id: 8, label: LOWBODY, length: 0.047165719165091095, volume: 0.06086209365602177,
  height: 0.5850914205344584}
- {id: 9, label: UNLABELED, length: 0.0175343898047878, volume: 0.0014320492624946299,
  height: 0.550632911392405}
- {id: 10, label: UNLABELED, length: 0.014719758442169564, volume: 0.00042961477874838895,
  height: 0.5126582278481012}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 6]
- [1, 7]
- [1, 8]
- [2, 4]
- [2, 5]
- [2, 8]
- [3, 5]
- [3, 9]
- [3, 10]
- [4, 5]
- [5, 9]
- [6, 7]
- [9, 10]
