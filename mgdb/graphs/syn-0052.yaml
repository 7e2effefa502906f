id: syn-0052
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2579263996417252, volume: 0.23360531882744034, height: 0.29948684354187144}
- {id: 1, label: LOWBODY, length: 0.08516072309880478, volume: 0.2044424297370807,
  height: 0.6968477531857814}
- {id: 2, label: LEG_A, length: 0.263578140513998, volume: 0.22741009368389242, height: 0.29588383011245756}
- {id: 3, label: ARM_B, length: 0.14321971420659318, volume: 0.08371109096403749,
  height: 0.7828638497652582}
- {id: 4, label: BODY, length: 0.021664122932049137, volume: 0.02357207615593835,
  height: 0.8215962441314555}
- {id: 5, label: HEAD, length: 0.07968833158974215, volume: 0.12284678150498642, height: 0.9225352112676055}
- {id: 6, label: ARM_A, length: 0.1487625680170875, volume: 0.10441220912662437, height: 0.666462543376199}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
