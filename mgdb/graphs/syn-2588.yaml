id: syn-2588
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.09173408470691838, volume: 0.20842886778032535, height: 0.7054655870445344}
- {id: 1, label: LEG_B, length: 0.22195161935891777, volume: 0.23998253084397858,
  height: 0.4712931995540692}
- {id: 2, label: LEG_A, length: 0.24378103376217242, volume: 0.2611638825199257, height: 0.28309785452642594}
- {id: 3, label: ARM_B, length: 0.16652916284496913, volume: 0.0984823670706409, height: 0.91006216006216}
- {id: 4, label: HEAD, length: 0.07142345302867026, volume: 0.10426902500272954, height: 0.9162087912087911}
- {id: 5, label: ARM_A, length: 0.18155960666442025, volume: 0.08679986898132984,
  height: 0.8025525525525525}
- {id: 6, label: UNLABELED, length: 0.02302103963393186, volume: 0.0008734578010699857,
  height: 0.8119658119658119}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
