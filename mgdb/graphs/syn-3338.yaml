id: syn-3338
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19836212372930384, volume: 0.1066280718336484, height: 0.7346215780998391}
- {id: 1, label: LOWBODY, length: 0.06112707893433539, volume: 0.10792769376181474,
  height: 0.5724637681159421}
- {id: 2, label: LEG_B, length: 0.2459715961443817, volume: 0.2317462192816635, height: 0.2475209763539282}
- {id: 3, label: BODY, length: 0.04890410510461434, volume: 0.07218809073724008, height: 0.7112184648416533}
- {id: 4, label: LEG_A, length: 0.23892840481046712, volume: 0.2375945179584121, height: 0.24303232998885171}
- {id: 5, label: HEAD_UPARM, length: 0.08835026552487128, volume: 0.15282372400756145,
  height: 0.8910024154589372}
- {id: 6, label: ARM_A, length: 0.11835642575202628, volume: 0.09109168241965973,
  height: 0.6266390614216705}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [3, 5]
- [3, 6]
