id: syn-1724
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13983897873113618, volume: 0.08180392880199207,
  height: 0.6801667659321026}
- {id: 1, label: BODY, length: 0.02760732165171985, volume: 0.03596790556119155, height: 0.7753424657534246}
- {id: 2, label: LEG_B, length: 0.2634153019785035, volume: 0.2457806880014756, height: 0.26930261519302606}
- {id: 3, label: LOWBODY, length: 0.07553790330982771, volume: 0.16517568938485658,
  height: 0.6575342465753424}
- {id: 4, label: HEAD_UPARM, length: 0.0813196737580319, volume: 0.15244858434012726,
  height: 0.8972602739726028}
- {id: 5, label: LEG_A, length: 0.25284149461454397, volume: 0.22595222724338282,
  height: 0.26301369863013685}
- {id: 6, label: ARM_A, length: 0.15943932595623705, volume: 0.09287097666697408,
  height: 0.7123287671232877}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
