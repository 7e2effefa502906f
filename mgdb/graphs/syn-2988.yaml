id: syn-2988
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.01758583954350714, volume: 0.001093693036820999,
  height: 0.5060975609756098}
- {id: 1, label: UNLABELED, length: 0.014762949436227097, volume: 0.004228946409041196,
  height: 0.5060975609756098}
- {id: 2, label: ARM_B, length: 0.16982307957463744, volume: 0.1014947138169887, height: 0.7089311334289815}
- {id: 3, label: HEAD, length: 0.08581289751168861, volume: 0.12818082391542107, height: 0.9135581061692969}
- {id: 4, label: BODY, length: 0.10349633018471105, volume: 0.27021509296390817, height: 0.6771064301552108}
- {id: 5, label: ARM_A, length: 0.13971022393233687, volume: 0.08778709442216552,
  height: 0.796829268292683}
- {id: 6, label: LEG_B, length: 0.23379808254413098, volume: 0.2129055778344878, height: 0.2644817073170732}
- {id: 7, label: LEG_A, length: 0.23501059727276083, volume: 0.1940940576011666, height: 0.2531707317073171}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
