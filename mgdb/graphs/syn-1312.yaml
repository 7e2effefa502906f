id: syn-1312
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18147375662679854, volume: 0.09746717941917518,
  height: 0.6729307432432432}
- {id: 1, label: LEG_B, length: 0.2445060046433288, volume: 0.24466251160323566, height: 0.2666871416871416}
- {id: 2, label: HEAD, length: 0.0781587744995569, volume: 0.11192149582283517, height: 0.8982263513513512}
- {id: 3, label: BODY, length: 0.08443463013971757, volume: 0.20925606683463732, height: 0.6755431902490727}
- {id: 4, label: ARM_A, length: 0.16610444870432617, volume: 0.0908367590505238, height: 0.7709692451071762}
- {id: 5, label: LEG_A, length: 0.24532238538627194, volume: 0.24585598726959293,
  height: 0.2835742719463649}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
