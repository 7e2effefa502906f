id: syn-3360
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1710998024582817, volume: 0.12060420108567384, height: 0.7272481406355646}
- {id: 1, label: LEG_B, length: 0.23904489651612962, volume: 0.20509794666037293,
  height: 0.2608243297318928}
- {id: 2, label: LOWBODY, length: 0.09325784796453865, volume: 0.20374085437809775,
  height: 0.6470588235294118}
- {id: 3, label: BODY, length: 0.0244451667767175, volume: 0.027259853670049565, height: 0.7756862745098038}
- {id: 4, label: HEAD, length: 0.08919743429646748, volume: 0.11942412084021714, height: 0.9}
- {id: 5, label: LEG_A, length: 0.2472208574172579, volume: 0.24061836204861933, height: 0.27630718954248373}
- {id: 6, label: ARM_A, length: 0.13573399457060709, volume: 0.08325466131696956,
  height: 0.7558823529411764}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
