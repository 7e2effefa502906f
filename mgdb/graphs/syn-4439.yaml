id: syn-4439
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2790
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2790
nodes:
- {id: 0, label: LEG_B, length: 0.22603073849852695, volume: 0.1691213814118842, height: 0.21463414634146338}
- {id: 1, label: LEG_A, length: 0.2066874222840031, volume: 0.15667851701371255, height: 0.22031249999999994}
- {id: 2, label: BODY_LEGS, length: 0.1202139185844273, volume: 0.36477907567293044,
  height: 0.6190705128205127}
- {id: 3, label: BODY, length: 0.021167245774905932, volume: 0.030091416962925343,
  height: 0.8052083333333333}
- {id: 4, label: HEAD, length: 0.07302396713396475, volume: 0.10614525139664804, height: 0.9125}
- {id: 5, label: ARM_B, length: 0.16622787597125357, volume: 0.07491112239715593,
  height: 0.7857142857142857}
- {id: 6, label: ARM_A, length: 0.18664883175291846, volume: 0.09827323514474354,
  height: 0.8350260416666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
