id: syn-3333
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1687024198992863, volume: 0.12903606634791337, height: 0.8321928967090257}
- {id: 1, label: LEG_B, length: 0.23972590869828583, volume: 0.2290301635086477, height: 0.2583034647550777}
- {id: 2, label: LOWBODY, length: 0.08576881235069622, volume: 0.18216161973909453,
  height: 0.5806451612903225}
- {id: 3, label: BODY, length: 0.017662556751407616, volume: 0.011215394604804913,
  height: 0.6827956989247312}
- {id: 4, label: LEG_A, length: 0.2424527506020612, volume: 0.2476241071955611, height: 0.2423655913978495}
- {id: 5, label: HEAD, length: 0.0748144221860036, volume: 0.11433799657635324, height: 0.7741935483870969}
- {id: 6, label: ARM_A, length: 0.17087312951225908, volume: 0.0865946520276253, height: 0.6263440860215055}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
