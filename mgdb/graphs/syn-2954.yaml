id: syn-2954
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.07579154163063827, volume: 0.18454398114041548, height: 0.5141509433962265}
- {id: 1, label: LEG_B, length: 0.2089523182119064, volume: 0.22926182407543833, height: 0.21698113207547168}
- {id: 2, label: ARM_B, length: 0.1793559612451117, volume: 0.10844261087372918, height: 0.8066037735849054}
- {id: 3, label: LEG_A, length: 0.22556062120306147, volume: 0.24767938706350373,
  height: 0.23604977920513848}
- {id: 4, label: UNLABELED, length: 0.010034399014002769, volume: 0.003683512597613084,
  height: 0.6037735849056604}
- {id: 5, label: HEAD, length: 0.11996561561598137, volume: 0.12546043907470164, height: 0.7046645702306079}
- {id: 6, label: ARM_A, length: 0.08201407749704023, volume: 0.08125828790334463,
  height: 0.6429892711801702}
- {id: 7, label: LOWARM_A, length: 0.09832546558225778, volume: 0.019669957271253865,
  height: 0.7838050314465409}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
