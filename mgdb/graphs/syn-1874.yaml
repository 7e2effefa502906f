id: syn-1874
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.374210676850713, volume: 0.19271211022480053, height: 0.7927378743705275}
- {id: 1, label: LOWBODY, length: 0.0662759979940112, volume: 0.0455039883973894,
  height: 0.6977567886658796}
- {id: 2, label: BODY, length: 0.06784812529885867, volume: 0.028462654097171858,
  height: 0.8441558441558442}
- {id: 3, label: BODY_LEGS, length: 0.3537182551869133, volume: 0.5784989122552574,
  height: 0.3385737069947596}
- {id: 4, label: LOWBODY, length: 0.05025145868565123, volume: 0.04405366207396664,
  height: 0.7483766233766233}
- {id: 5, label: HEAD, length: 0.0876954859838526, volume: 0.11076867295141406, height: 0.908225108225108}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
