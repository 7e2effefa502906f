id: syn-4242
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.17361697394364164, volume: 0.09487791932059449,
  height: 0.763888888888889}
- {id: 1, label: BODY, length: 0.016895366847602598, volume: 0.019904458598726114,
  height: 0.7847222222222222}
- {id: 2, label: HEAD, length: 0.07372911402713629, volume: 0.11796709129511677, height: 0.9027777777777778}
- {id: 3, label: LOWBODY, length: 0.07324998545792014, volume: 0.16746284501061573,
  height: 0.6729497354497354}
- {id: 4, label: LEG_B, length: 0.2507378707766603, volume: 0.25610403397027603, height: 0.2545311268715522}
- {id: 5, label: ARM_A, length: 0.18340557783343372, volume: 0.1045647558386412, height: 0.7885304659498206}
- {id: 6, label: LEG_A, length: 0.22836511111360536, volume: 0.23911889596602973,
  height: 0.41416416416416424}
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
