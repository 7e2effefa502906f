id: syn-3493
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1889307493794475, volume: 0.13672809956917184, height: 0.9098915989159891}
- {id: 1, label: LEG_B, length: 0.2213461217920562, volume: 0.23767352800382957, height: 0.275185577942736}
- {id: 2, label: BODY, length: 0.07163591844739954, volume: 0.16963858305409285, height: 0.6410060975609757}
- {id: 3, label: HEAD, length: 0.09069681285816737, volume: 0.08909765438008616, height: 0.865211810012837}
- {id: 4, label: LEG_A, length: 0.23845964814348192, volume: 0.23683580660603157,
  height: 0.2474892395982783}
- {id: 5, label: ARM_A, length: 0.1889307493794475, volume: 0.13002632838678793, height: 0.9098915989159891}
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
