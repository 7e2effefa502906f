id: syn-4479
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.20173741174940268, volume: 0.23054240014297203,
  height: 0.3583333333333333}
- {id: 1, label: LOWBODY, length: 0.06532842395481678, volume: 0.17031543204360647,
  height: 0.69}
- {id: 2, label: LEG_A, length: 0.24510471700288183, volume: 0.2235725136270217, height: 0.28617886178861784}
- {id: 3, label: BODY, length: 0.030984711039604273, volume: 0.03476007506031633,
  height: 0.7833333333333333}
- {id: 4, label: ARM_A, length: 0.1793148827712496, volume: 0.11178625681351086, height: 0.642}
- {id: 5, label: ARM_B, length: 0.1475932182921907, volume: 0.08068984005004022, height: 0.7270833333333333}
- {id: 6, label: HEAD, length: 0.0857448270746265, volume: 0.14547404164060407, height: 0.905128205128205}
- {id: 7, label: UNLABELED, length: 0.025340450719817317, volume: 0.0017871503887052099,
  height: 0.6599999999999999}
- {id: 8, label: UNLABELED, length: 0.018851357395410415, volume: 0.0010722902332231258,
  height: 0.6875}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
