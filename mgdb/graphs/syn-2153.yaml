id: syn-2153
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18721793658809083, volume: 0.11565281899109792,
  height: 0.6969696969696969}
- {id: 1, label: LOWBODY, length: 0.08667777975353345, volume: 0.2107566765578635,
  height: 0.6558441558441558}
- {id: 2, label: LEG_B, length: 0.23364863342380376, volume: 0.2057121661721068, height: 0.26692247146792597}
- {id: 3, label: BODY, length: 0.027487378465174486, volume: 0.034198813056379826,
  height: 0.7913419913419912}
- {id: 4, label: HEAD, length: 0.0805092444590969, volume: 0.11735905044510386, height: 0.9090909090909091}
- {id: 5, label: LEG_A, length: 0.23153142405949803, volume: 0.24584569732937686,
  height: 0.27932385075242216}
- {id: 6, label: ARM_A, length: 0.15292760325080257, volume: 0.07047477744807121,
  height: 0.7319480519480519}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
