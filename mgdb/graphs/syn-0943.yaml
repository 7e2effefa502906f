id: syn-0943
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1781561355716121, volume: 0.10517097581317766, height: 0.6747638326585697}
- {id: 1, label: LEG_B, length: 0.24381010925219807, volume: 0.27889908256880735,
  height: 0.24703651019440495}
- {id: 2, label: BODY, length: 0.05697829828578794, volume: 0.12418682235195999, height: 0.5980861244019139}
- {id: 3, label: HEAD, length: 0.10003191178230582, volume: 0.12218515429524604, height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.2428674095364838, volume: 0.2648040033361135, height: 0.24703651019440495}
- {id: 5, label: ARM_A, length: 0.1781561355716121, volume: 0.1047539616346956, height: 0.6747638326585697}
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
