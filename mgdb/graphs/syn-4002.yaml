id: syn-4002
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_B, length: 0.2506486704489646, volume: 0.24365413329713587, height: 0.2931818181818181}
- {id: 1, label: LEG_A, length: 0.23220923593925846, volume: 0.25247726347224103,
  height: 0.40714285714285714}
- {id: 2, label: LOWBODY, length: 0.07097525280666774, volume: 0.15135061761911223,
  height: 0.6714285714285715}
- {id: 3, label: BODY, length: 0.014887850777938083, volume: 0.010044794353196686,
  height: 0.7571428571428572}
- {id: 4, label: ARM_A, length: 0.2251614761158164, volume: 0.11850142527487444, height: 0.696638655462185}
- {id: 5, label: ARM_B, length: 0.1013267564141661, volume: 0.06569838468847562, height: 0.7243697478991595}
- {id: 6, label: HEAD_UPARM, length: 0.10479075749718868, volume: 0.15827338129496402,
  height: 0.8857142857142858}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
