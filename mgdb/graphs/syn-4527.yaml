id: syn-4527
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 375
nodes:
- {id: 0, label: LEG_A, length: 0.23161800629301801, volume: 0.20754217080279078,
  height: 0.22139948167345427}
- {id: 1, label: ARM_A, length: 0.16872542786035286, volume: 0.10509582266183873,
  height: 0.8511018463371054}
- {id: 2, label: BODY_LEGS, length: 0.12416281121509022, volume: 0.2917954605669875,
  height: 0.5965753424657536}
- {id: 3, label: LEG_B, length: 0.22890813778670135, volume: 0.185728163914157, height: 0.22028878193261758}
- {id: 4, label: HEAD, length: 0.06930641662937007, volume: 0.11666519473637726, height: 0.8276255707762556}
- {id: 5, label: ARM_B, length: 0.17727920021546753, volume: 0.09317318731784861,
  height: 0.857876712328767}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
