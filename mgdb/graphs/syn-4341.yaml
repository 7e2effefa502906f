id: syn-4341
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_B, length: 0.23240952349639268, volume: 0.25848493076296497,
  height: 0.25604686318972025}
- {id: 1, label: ARM_B, length: 0.20247126964484863, volume: 0.10616345370621776,
  height: 0.8197751322751324}
- {id: 2, label: HEAD, length: 0.0776831946677713, volume: 0.12326907412435514, height: 0.7973544973544973}
- {id: 3, label: LOWBODY, length: 0.07759446575728154, volume: 0.1880260657073038,
  height: 0.5947089947089947}
- {id: 4, label: BODY, length: 0.013485533589996941, volume: 0.01982079826228618,
  height: 0.6931216931216931}
- {id: 5, label: LEG_A, length: 0.2448515204333767, volume: 0.23676350800977464, height: 0.22906112799729805}
- {id: 6, label: ARM_A, length: 0.151504492410332, volume: 0.06747216942709747, height: 0.8072562358276644}
edges:
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
