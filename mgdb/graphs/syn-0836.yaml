id: syn-0836
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17203121862928533, volume: 0.10608302149508311,
  height: 0.8484848484848484}
- {id: 1, label: LEG_B, length: 0.24872884824513028, volume: 0.24071012096423292,
  height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.0799966573051209, volume: 0.203376555565225, height: 0.6720386784850927}
- {id: 3, label: HEAD, length: 0.08169160483780986, volume: 0.11748324775911584, height: 0.9092465753424657}
- {id: 4, label: LEG_A, length: 0.2455204523533683, volume: 0.22974501784004875, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.1720312186292853, volume: 0.10260203637629449, height: 0.8484848484848484}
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
