id: syn-4282
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 210
nodes:
- {id: 0, label: HEAD_BODY_UPARMS, length: 0.10834241445131929, volume: 0.2118332699860636,
  height: 0.891304347826087}
- {id: 1, label: BODY, length: 0.04213427118190211, volume: 0.048904092233624734,
  height: 0.7453416149068323}
- {id: 2, label: ARM_B, length: 0.12037288806100188, volume: 0.09768148992778411,
  height: 0.6273291925465837}
- {id: 3, label: ARM_A, length: 0.1432890089992899, volume: 0.08893956670467504, height: 0.7101449275362319}
- {id: 4, label: LEG_B, length: 0.27417072312184726, volume: 0.23932598505004435,
  height: 0.2980466288594832}
- {id: 5, label: LOWBODY, length: 0.03859168014448943, volume: 0.06524768782465476,
  height: 0.6666666666666667}
- {id: 6, label: LEG_A, length: 0.2730990140401501, volume: 0.24806790827315348, height: 0.313169502205419}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
