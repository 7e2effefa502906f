id: syn-2193
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17688946528625624, volume: 0.10612551672303647,
  height: 0.738157894736842}
- {id: 1, label: LEG_B, length: 0.2470322841080575, volume: 0.2414881623449831, height: 0.2673572228443448}
- {id: 2, label: BODY, length: 0.07433908081069145, volume: 0.18233746711762497, height: 0.665296052631579}
- {id: 3, label: HEAD, length: 0.08309239500483019, volume: 0.1284479518977828, height: 0.8939628482972135}
- {id: 4, label: LEG_A, length: 0.24175730950390825, volume: 0.23615182262307408,
  height: 0.28289473684210525}
- {id: 5, label: ARM_A, length: 0.17688946528625632, volume: 0.10544907929349868,
  height: 0.738157894736842}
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
