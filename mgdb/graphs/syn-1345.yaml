id: syn-1345
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25362037137883925, volume: 0.26566281258402796,
  height: 0.2204732510288066}
- {id: 1, label: LOWBODY, length: 0.06681888035805784, volume: 0.166173702608228,
  height: 0.5308641975308641}
- {id: 2, label: ARM_B, length: 0.17821532908601187, volume: 0.07555794568432375,
  height: 0.8318433375904639}
- {id: 3, label: LEG_A, length: 0.2342966340572136, volume: 0.24038720086044638, height: 0.21780588176252133}
- {id: 4, label: BODY, length: 0.024758515571319997, volume: 0.0445012100026889, height: 0.6411522633744855}
- {id: 5, label: HEAD, length: 0.07223558606811326, volume: 0.11011024468943265, height: 0.7469135802469135}
- {id: 6, label: ARM_A, length: 0.17005468348044409, volume: 0.09760688357085237,
  height: 0.7176103306371504}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
