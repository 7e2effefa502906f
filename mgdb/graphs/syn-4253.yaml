id: syn-4253
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_B, length: 0.1909862046074383, volume: 0.10986315517686548, height: 0.6201325600662799}
- {id: 1, label: BODY, length: 0.0922180481052778, volume: 0.229150529305448, height: 0.6614194973764154}
- {id: 2, label: UNLABELED, length: 0.01462328750525076, volume: 0.007229537825974696,
  height: 0.7887323943661971}
- {id: 3, label: HEAD, length: 0.08105246584675067, volume: 0.10934675961786729, height: 0.9014084507042254}
- {id: 4, label: LEG_B, length: 0.25162166497212785, volume: 0.22773044151820296,
  height: 0.25027945450480665}
- {id: 5, label: ARM_A, length: 0.14294806021725004, volume: 0.08985282726568551,
  height: 0.7121861604409064}
- {id: 6, label: LEG_A, length: 0.22655026874590464, volume: 0.2268267492899561, height: 0.2935576421491914}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
