id: syn-4369
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_A, length: 0.16230569902863504, volume: 0.09099087520884204,
  height: 0.8278967867575463}
- {id: 1, label: LEG_A, length: 0.20497705101266653, volume: 0.15717774065030202,
  height: 0.21149789029535865}
- {id: 2, label: HEAD, length: 0.08555710761550495, volume: 0.1056419483356895, height: 0.9101265822784808}
- {id: 3, label: BODY_LEGS, length: 0.13705486556369595, volume: 0.38182752859529623,
  height: 0.6269879909120415}
- {id: 4, label: LEG_B, length: 0.22063442998656219, volume: 0.15666366790900912,
  height: 0.21724548306826783}
- {id: 5, label: ARM_B, length: 0.1894708467929353, volume: 0.10769823930086106, height: 0.8701572688914462}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
