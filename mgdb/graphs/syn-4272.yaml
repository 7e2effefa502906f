id: syn-4272
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.16742455906668507, volume: 0.11176317162232655,
  height: 0.7516049382716048}
- {id: 1, label: BODY, length: 0.1481057322068136, volume: 0.3302034428794992, height: 0.6338888888888891}
- {id: 2, label: HEAD_UPARM, length: 0.09571137518187224, volume: 0.14345331246739698,
  height: 0.9057777777777777}
- {id: 3, label: LEG_B, length: 0.23941630167893954, volume: 0.17214397496087636,
  height: 0.2223333333333333}
- {id: 4, label: ARM_A, length: 0.1393759919904777, volume: 0.08215962441314555, height: 0.7206060606060606}
- {id: 5, label: LEG_A, length: 0.2099660398752118, volume: 0.16027647365675535, height: 0.26549019607843133}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
