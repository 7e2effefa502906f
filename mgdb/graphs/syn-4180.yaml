id: syn-4180
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 270
nodes:
- {id: 0, label: UNLABELED, length: 0.02063897325561785, volume: 0.005668934240362812,
  height: 0.6825396825396826}
- {id: 1, label: UNLABELED, length: 0.031878411048822046, volume: 0.005416981607457797,
  height: 0.7089947089947088}
- {id: 2, label: ARM_A, length: 0.16898714639301876, volume: 0.10115898211136305,
  height: 0.6957501280081924}
- {id: 3, label: ARM_B, length: 0.04675883109438137, volume: 0.026203073822121437,
  height: 0.7599206349206349}
- {id: 4, label: ARM_A, length: 0.039978844428440304, volume: 0.029604434366339125,
  height: 0.7868480725623583}
- {id: 5, label: LOWBODY, length: 0.057672167680765864, volume: 0.028848576467624083,
  height: 0.7250793650793651}
- {id: 6, label: BODY, length: 0.01976868560358436, volume: 0.021793902746283695,
  height: 0.8007936507936507}
- {id: 7, label: HEAD, length: 0.07188492463225542, volume: 0.11753590325018895, height: 0.9032967032967032}
- {id: 8, label: LOWBODY, length: 0.08524980123449039, volume: 0.15923406399596873,
  height: 0.6521693121693123}
- {id: 9, label: LEG_A, length: 0.047864717334964536, volume: 0.044847568657092454,
  height: 0.5228174603174602}
- {id: 10, label: LEG_A, length: 0.2060428301680068, volume: 0.26366843033509696,
  height: 0.45278795278795275}
- {id: 11, label: LEG_B, length: 0.2032746671256523, volume: 0.19601914840010076,
  height: 0.24801587301587302}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [8, 11]
- [9, 10]
- [9, 11]
- [10, 11]
