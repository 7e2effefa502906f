id: syn-3837
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2700
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2700
nodes:
- {id: 0, label: LEG_B, length: 0.28709609244528456, volume: 0.23362609786700125,
  height: 0.2589566310496543}
- {id: 1, label: BODY_ARM, length: 0.062418050997083266, volume: 0.13036386449184442,
  height: 0.6824324324324325}
- {id: 2, label: LOWARM_B, length: 0.041435967266139795, volume: 0.060225846925972396,
  height: 0.581081081081081}
- {id: 3, label: LEG_A, length: 0.31193291626593667, volume: 0.22823086574654955,
  height: 0.25352526439482953}
- {id: 4, label: LOWARM_A, length: 0.13164652050156908, volume: 0.08946047678795482,
  height: 0.5960170697012802}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.12403448525784691, volume: 0.20840652446675031,
  height: 0.8716216216216216}
- {id: 6, label: ARM_A, length: 0.041435967266139795, volume: 0.04968632371392723,
  height: 0.7142857142857143}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
