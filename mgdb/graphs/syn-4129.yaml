id: syn-4129
topology: ARM+ARM_C+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 90
nodes:
- {id: 0, label: LOWBODY, length: 0.060177158572006, volume: 0.0359400173503532, height: 0.7608695652173912}
- {id: 1, label: ARM_C, length: 0.2088227122810039, volume: 0.10744825876812492, height: 0.7733494363929146}
- {id: 2, label: ARM_A, length: 0.10753268978155417, volume: 0.08129879786838518,
  height: 0.7768115942028984}
- {id: 3, label: HEAD, length: 0.05644512480198613, volume: 0.10137563514685835, height: 0.9347826086956521}
- {id: 4, label: BODY, length: 0.01836402788045516, volume: 0.011525591770975337,
  height: 0.8478260869565217}
- {id: 5, label: LOWBODY, length: 0.12839590908179935, volume: 0.3083405626471682,
  height: 0.673473869126043}
- {id: 6, label: LEG_A, length: 0.20519835419525212, volume: 0.17288387656463006,
  height: 0.22946859903381644}
- {id: 7, label: LEG_B, length: 0.21506402340594302, volume: 0.18118725988350476,
  height: 0.2360956273999752}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
