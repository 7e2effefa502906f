id: syn-4710
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2805
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2805
nodes:
- {id: 0, label: LEG_A, length: 0.19461248016373542, volume: 0.1463856294364769, height: 0.20735294117647057}
- {id: 1, label: LEG_B, length: 0.192018889679273, volume: 0.14117050557728525, height: 0.20200860832137732}
- {id: 2, label: BODY_LEGS, length: 0.14153877250238303, volume: 0.36216137911053164,
  height: 0.6061437908496733}
- {id: 3, label: LOWBODY, length: 0.05217806312713881, volume: 0.032666956395769955,
  height: 0.7536541889483066}
- {id: 4, label: ARM_B, length: 0.1451144571391561, volume: 0.07134579168477474, height: 0.7914027149321265}
- {id: 5, label: ARM_A, length: 0.17829327771225242, volume: 0.11263218890337534,
  height: 0.8642156862745097}
- {id: 6, label: BODY, length: 0.013144831623647947, volume: 0.01224105461393597,
  height: 0.7986928104575164}
- {id: 7, label: HEAD, length: 0.08309922805241321, volume: 0.12139649427785021, height: 0.9111111111111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
