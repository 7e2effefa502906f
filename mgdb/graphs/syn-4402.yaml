id: syn-4402
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1950
nodes:
- {id: 0, label: LEG_B, length: 0.26151845274410584, volume: 0.24244031830238724,
  height: 0.25730496453900703}
- {id: 1, label: LOWBODY, length: 0.08177094642905193, volume: 0.1952254641909814,
  height: 0.66}
- {id: 2, label: LEG_A, length: 0.2537439096669615, volume: 0.23143236074270557, height: 0.2628985507246376}
- {id: 3, label: ARM_B, length: 0.17756598355237382, volume: 0.0973474801061008, height: 0.8712643678160918}
- {id: 4, label: BODY, length: 0.012695775681527428, volume: 0.011140583554376656,
  height: 0.7733333333333333}
- {id: 5, label: HEAD, length: 0.08363019973140001, volume: 0.13779840848806366, height: 0.8866666666666667}
- {id: 6, label: ARM_A, length: 0.1290747321945795, volume: 0.0846153846153846, height: 0.7746031746031742}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
