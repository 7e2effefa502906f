id: syn-4177
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1140
nodes:
- {id: 0, label: UNLABELED, length: 0.02970252019353591, volume: 0.0008681632146843607,
  height: 0.45599999999999996}
- {id: 1, label: ARM_A, length: 0.16196699448677757, volume: 0.09884658315763364,
  height: 0.6345679012345679}
- {id: 2, label: LEG_A, length: 0.2113605216964083, volume: 0.13940220761503164, height: 0.18259259259259256}
- {id: 3, label: BODY, length: 0.02351669270560464, volume: 0.019719707304973334,
  height: 0.725}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.10787267253331947, volume: 0.18491876472776886,
  height: 0.8733333333333332}
- {id: 5, label: LEG_B, length: 0.16013125232520212, volume: 0.13010045888627064,
  height: 0.19999999999999998}
- {id: 6, label: BODY_LEGS, length: 0.143070610908547, volume: 0.3253131588738683,
  height: 0.5402777777777779}
- {id: 7, label: ARM_B, length: 0.05776121569449022, volume: 0.052213816197445126,
  height: 0.6859999999999999}
- {id: 8, label: LOWARM_A, length: 0.10461751945611478, volume: 0.0486171400223242,
  height: 0.6059649122807017}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [3, 8]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
