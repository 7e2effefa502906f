id: syn-4224
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.1631868861691946, volume: 0.09580291970802919, height: 0.8248069498069499}
- {id: 1, label: HEAD, length: 0.07609283395025787, volume: 0.12017726798748697, height: 0.9054054054054054}
- {id: 2, label: BODY, length: 0.019371705779737524, volume: 0.0147288842544317, height: 0.7905405405405405}
- {id: 3, label: LOWBODY, length: 0.09196153737769165, volume: 0.22510427528675706,
  height: 0.6621621621621622}
- {id: 4, label: ARM_A, length: 0.1927265347941299, volume: 0.11222627737226278, height: 0.8702702702702705}
- {id: 5, label: LEG_B, length: 0.2474305580970133, volume: 0.21637122002085507, height: 0.27702702702702703}
- {id: 6, label: LEG_A, length: 0.2092299438319751, volume: 0.21558915537017728, height: 0.429054054054054}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
