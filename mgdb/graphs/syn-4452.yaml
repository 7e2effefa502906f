id: syn-4452
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.16689186008958126, volume: 0.08686055569981822,
  height: 0.8620689655172414}
- {id: 1, label: BODY, length: 0.012454208207447701, volume: 0.01337314983121267,
  height: 0.8024691358024693}
- {id: 2, label: HEAD, length: 0.08161456845911548, volume: 0.11204881848870422, height: 0.9074074074074074}
- {id: 3, label: BODY_LEGS, length: 0.16418930973357376, volume: 0.4609192417553882,
  height: 0.5925925925925926}
- {id: 4, label: LEG_B, length: 0.17289929574550977, volume: 0.11010127239678004,
  height: 0.2098765432098766}
- {id: 5, label: ARM_A, length: 0.18621720770244082, volume: 0.09997403271877434,
  height: 0.872162485065711}
- {id: 6, label: LEG_A, length: 0.18802611422556895, volume: 0.11607374707868084,
  height: 0.19753086419753088}
- {id: 7, label: UNLABELED, length: 0.027707435836762283, volume: 0.0006491820306413919,
  height: 0.9728395061728394}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
