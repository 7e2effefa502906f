id: syn-4210
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_B, length: 0.24409768856139022, volume: 0.21964794201397878,
  height: 0.2449477351916376}
- {id: 1, label: LEG_A, length: 0.20623910828888728, volume: 0.24139269997411336,
  height: 0.42857142857142866}
- {id: 2, label: BODY, length: 0.0990939544616255, volume: 0.24436966088532228, height: 0.65}
- {id: 3, label: ARM_B, length: 0.18432402941399592, volume: 0.085555267926482, height: 0.7975369458128081}
- {id: 4, label: UNLABELED, length: 0.011248953373865868, volume: 0.005695055656225731,
  height: 0.7857142857142857}
- {id: 5, label: HEAD, length: 0.08170457923088821, volume: 0.10768832513590473, height: 0.9}
- {id: 6, label: ARM_A, length: 0.17329168666934702, volume: 0.09565104840797306,
  height: 0.7142857142857143}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
