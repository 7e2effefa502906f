id: syn-0431
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1530357613509301, volume: 0.08543949899351377, height: 0.7953030303030303}
- {id: 1, label: LEG_B, length: 0.22998437893055695, volume: 0.2382017445761575, height: 0.2278012684989429}
- {id: 2, label: BODY, length: 0.09329659001509039, volume: 0.222545291881011, height: 0.5572638146167558}
- {id: 3, label: LEG_A, length: 0.2562268945270409, volume: 0.2358532766718855, height: 0.2334486166007905}
- {id: 4, label: UNLABELED, length: 0.013563804831154155, volume: 0.00883471259226124,
  height: 0.6616161616161615}
- {id: 5, label: HEAD, length: 0.06586549600445926, volume: 0.11585774994408413, height: 0.7386363636363636}
- {id: 6, label: ARM_A, length: 0.1880270743407682, volume: 0.09326772534108702, height: 0.8245738636363636}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
