id: syn-4105
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 690
nodes:
- {id: 0, label: UNLABELED, length: 0.02329217369382489, volume: 0.0099113197704747,
  height: 0.020833333333333336}
- {id: 1, label: LEG_A, length: 0.17239216625512666, volume: 0.12102243088158579,
  height: 0.2301169590643275}
- {id: 2, label: BODY_LEGS, length: 0.15446474546369476, volume: 0.4091027647365675,
  height: 0.5921052631578947}
- {id: 3, label: LEG_B, length: 0.22321119070335532, volume: 0.1482785602503912, height: 0.18409510618651895}
- {id: 4, label: ARM_A, length: 0.1540441343994532, volume: 0.07603025560772038, height: 0.8294534412955464}
- {id: 5, label: BODY, length: 0.02512298939223076, volume: 0.030255607720396448,
  height: 0.7885964912280701}
- {id: 6, label: HEAD, length: 0.08339458802632546, volume: 0.10863328116849243, height: 0.9078947368421051}
- {id: 7, label: ARM_B, length: 0.16407801206598893, volume: 0.0967657798643714, height: 0.7098515519568152}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
