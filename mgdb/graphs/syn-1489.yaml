id: syn-1489
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1959043880457711, volume: 0.15744513076619795, height: 0.7349420849420848}
- {id: 1, label: LEG_B, length: 0.22023617267656562, volume: 0.19660927848600343,
  height: 0.27639849151477053}
- {id: 2, label: BODY, length: 0.0823843523177346, volume: 0.17965567091602053, height: 0.6828078078078077}
- {id: 3, label: HEAD, length: 0.0671306310173072, volume: 0.10921277434616902, height: 0.9111969111969112}
- {id: 4, label: LOWBODY, length: 0.014026677794947153, volume: 0.011696674990143253,
  height: 0.5548048048048049}
- {id: 5, label: ARM_A, length: 0.19002147550272633, volume: 0.14587987909055067,
  height: 0.7323794382617911}
- {id: 6, label: LEG_A, length: 0.23029630264494802, volume: 0.19950059140491525,
  height: 0.24794794794794783}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
