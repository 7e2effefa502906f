id: syn-3330
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.011915479028018268, volume: 0.00030360070435363407,
  height: 0.4789473684210526}
- {id: 1, label: UNLABELED, length: 0.013024719255750565, volume: 0.00030360070435363407,
  height: 0.4789473684210526}
- {id: 2, label: UNLABELED, length: 0.01974221206230939, volume: 0.0021252049304754383,
  height: 0.5157894736842106}
- {id: 3, label: UNLABELED, length: 0.0208514522900417, volume: 0.0010929625356730828,
  height: 0.5157894736842106}
- {id: 4, label: ARM_B, length: 0.11583639069660207, volume: 0.08136498876677394,
  height: 0.6456140350877194}
- {id: 5, label: BODY, length: 0.01731999493544609, volume: 0.019491165219503306,
  height: 0.667543859649123}
- {id: 6, label: HEAD, length: 0.07285013843018537, volume: 0.120468759487522, height: 0.768421052631579}
- {id: 7, label: LOWBODY, length: 0.06312846885174819, volume: 0.17645272937033213,
  height: 0.5635964912280702}
- {id: 8, label: LEG_B, length: 0.22129376215778498, volume: 0.24488432813164127,
  height: 0.22373581011351906}
- {id: 9, label: ARM_A, length: 0.1568973615846314, volume: 0.10808185074989372, height: 0.8017543859649122}
- {id: 10, label: LEG_A, length: 0.22725022965381358, volume: 0.24209120165158782,
  height: 0.22926315789473686}
- {id: 11, label: UNLABELED, length: 0.018434910507928764, volume: 0.0020644847896047116,
  height: 0.9828947368421053}
- {id: 12, label: UNLABELED, length: 0.04145488054573977, volume: 0.001275122958285263,
  height: 0.968421052631579}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 9]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 10]
- [9, 11]
- [9, 12]
- [11, 12]
