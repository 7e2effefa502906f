id: syn-2558
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24527849775265392, volume: 0.23752189141856392,
  height: 0.30137108262108264}
- {id: 1, label: BODY, length: 0.08150423748956723, volume: 0.20369964973730295, height: 0.7174459527400703}
- {id: 2, label: ARM_B, length: 0.18284403904369792, volume: 0.1026707530647986, height: 0.8717948717948719}
- {id: 3, label: LEG_A, length: 0.2413839177258612, volume: 0.2475919439579685, height: 0.2915023011176857}
- {id: 4, label: UNLABELED, length: 0.01284557550115818, volume: 0.008647110332749562,
  height: 0.8347578347578347}
- {id: 5, label: HEAD, length: 0.06461719569046918, volume: 0.11536777583187391, height: 0.9389499389499391}
- {id: 6, label: ARM_A, length: 0.17152653679659222, volume: 0.08450087565674255,
  height: 0.9048840048840047}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
