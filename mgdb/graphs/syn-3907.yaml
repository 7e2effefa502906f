id: syn-3907
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1980
nodes:
- {id: 0, label: ARM_B, length: 0.15696089270357394, volume: 0.08362276248998131,
  height: 0.8004079254079254}
- {id: 1, label: HEAD, length: 0.08736619180507872, volume: 0.11301095378039007, height: 0.7722222222222221}
- {id: 2, label: BODY, length: 0.014932542625544554, volume: 0.013091103393000266,
  height: 0.6717171717171717}
- {id: 3, label: ARM_A, length: 0.20041250783893208, volume: 0.09938551963665508,
  height: 0.82012987012987}
- {id: 4, label: BODY_LEGS, length: 0.15417658894575817, volume: 0.42065188351589633,
  height: 0.5056818181818181}
- {id: 5, label: LEG_B, length: 0.19170230303766916, volume: 0.13051028586695165,
  height: 0.1661096256684492}
- {id: 6, label: LEG_A, length: 0.1944489730434433, volume: 0.1397274913171253, height: 0.1661096256684492}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
