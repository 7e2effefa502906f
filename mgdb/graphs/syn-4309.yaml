id: syn-4309
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_A, length: 0.24448459464739825, volume: 0.17247183736889812,
  height: 0.2299412915851272}
- {id: 1, label: BODY, length: 0.13709969685868703, volume: 0.30195519875695975, height: 0.6513075965130758}
- {id: 2, label: ARM_A, length: 0.15716041055108398, volume: 0.08390521817946395,
  height: 0.7057772483621204}
- {id: 3, label: LEG_B, length: 0.24579004356561737, volume: 0.17350770426000262,
  height: 0.2534246575342466}
- {id: 4, label: HEAD_UPARM, length: 0.09501287867678208, volume: 0.17402563770555485,
  height: 0.9099804305283757}
- {id: 5, label: ARM_B, length: 0.12045237570043123, volume: 0.09413440372912081,
  height: 0.6978243352135375}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
