id: syn-1689
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1814530613599665, volume: 0.10355057900277538, height: 0.8251748251748251}
- {id: 1, label: LEG_B, length: 0.24428557497771314, volume: 0.2516987271509235, height: 0.22664835164835162}
- {id: 2, label: BODY, length: 0.07538764554997307, volume: 0.18614221456598715, height: 0.5720749838396898}
- {id: 3, label: HEAD, length: 0.0739352205885036, volume: 0.11369509043927647, height: 0.7630494505494505}
- {id: 4, label: LEG_A, length: 0.24388550557079525, volume: 0.2421284333429036, height: 0.22664835164835162}
- {id: 5, label: ARM_A, length: 0.1810529919530486, volume: 0.10278495549813377, height: 0.8251748251748251}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
