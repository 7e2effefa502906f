id: syn-2559
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1813298024311708, volume: 0.10818171914151871, height: 0.8130511463844798}
- {id: 1, label: HEAD, length: 0.07458404084174397, volume: 0.11471837890837784, height: 0.9127572016460906}
- {id: 2, label: BODY, length: 0.08674271809476142, volume: 0.20045756618368019, height: 0.6982167352537724}
- {id: 3, label: ARM_A, length: 0.18862190199154544, volume: 0.08530340995751173,
  height: 0.8089668615984406}
- {id: 4, label: LEG_B, length: 0.23432043981945364, volume: 0.25253295565965794,
  height: 0.308157831033648}
- {id: 5, label: LEG_A, length: 0.23440109682132487, volume: 0.23880597014925378,
  height: 0.2903703703703704}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
