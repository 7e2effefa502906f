id: syn-1770
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWBODY, length: 0.08143396438096215, volume: 0.2051720859478988,
  height: 0.6219512195121951}
- {id: 1, label: LEG_B, length: 0.2365476399799419, volume: 0.23198326678075676, height: 0.2625646711012565}
- {id: 2, label: LEG_A, length: 0.24845313688063705, volume: 0.24139570260505797,
  height: 0.25672990063233964}
- {id: 3, label: BODY, length: 0.013908657484121484, volume: 0.014736641947138238,
  height: 0.7303523035230352}
- {id: 4, label: ARM_B, length: 0.1849398592772052, volume: 0.09003612854154781, height: 0.8992918961447678}
- {id: 5, label: HEAD, length: 0.07764732233026686, volume: 0.12226659060657918, height: 0.8292682926829268}
- {id: 6, label: ARM_A, length: 0.1570694196668653, volume: 0.0944095835710211, height: 0.7618672960923157}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
