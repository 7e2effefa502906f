id: syn-0054
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16718181061378742, volume: 0.09911788291900561,
  height: 0.7302423603793466}
- {id: 1, label: LEG_B, length: 0.2628266671397824, volume: 0.27538091419406574, height: 0.29462432544624323}
- {id: 2, label: BODY, length: 0.06918137501445708, volume: 0.17481956696070572, height: 0.6842290129961363}
- {id: 3, label: UNLABELED, length: 0.014425672981164483, volume: 0.006575781876503609,
  height: 0.7808219178082191}
- {id: 4, label: HEAD, length: 0.09885179746266369, volume: 0.12157177225340818, height: 0.8972602739726028}
- {id: 5, label: LEG_A, length: 0.2360050905329925, volume: 0.23095429029671213, height: 0.4686073059360731}
- {id: 6, label: ARM_A, length: 0.15152758625515247, volume: 0.09157979149959904,
  height: 0.7522334723049434}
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
