id: syn-3431
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1711597740581458, volume: 0.11254265207671492, height: 0.6284444444444445}
- {id: 1, label: LEG_B, length: 0.25082567546538476, volume: 0.23090951876691376,
  height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.08200489483831896, volume: 0.1645487704435816, height: 0.6274509803921569}
- {id: 3, label: HEAD, length: 0.09276741535327426, volume: 0.1415460642428521, height: 0.8792982456140349}
- {id: 4, label: LEG_A, length: 0.2410410042685389, volume: 0.2373220378868102, height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.16220123601633743, volume: 0.11313095658312743,
  height: 0.6711111111111111}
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
