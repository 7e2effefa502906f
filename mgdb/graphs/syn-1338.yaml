id: syn-1338
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1479899285013421, volume: 0.07838926174496645, height: 0.8590686274509803}
- {id: 1, label: LEG_B, length: 0.22728633961234085, volume: 0.24738255033557047,
  height: 0.4885222381635581}
- {id: 2, label: BODY, length: 0.03008956418011998, volume: 0.04523489932885906, height: 0.8602941176470589}
- {id: 3, label: LOWBODY, length: 0.07583838355011431, volume: 0.17073825503355705,
  height: 0.7279411764705883}
- {id: 4, label: HEAD, length: 0.08132452426479489, volume: 0.12187919463087249, height: 0.9524886877828055}
- {id: 5, label: LEG_A, length: 0.27092215481892107, volume: 0.2444295302013423, height: 0.2898284313725491}
- {id: 6, label: ARM_A, length: 0.16654910507236692, volume: 0.09194630872483221,
  height: 0.8478701825557807}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
