id: syn-3050
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: LEG_B, length: 0.24055650539106765, volume: 0.22730941375009173,
  height: 0.2618164967562558}
- {id: 1, label: ARM_B, length: 0.1651097299150099, volume: 0.10917895663658375, height: 0.6951807228915663}
- {id: 2, label: BODY, length: 0.09077238427774613, volume: 0.21234133098539876, height: 0.6753329105897274}
- {id: 3, label: HEAD, length: 0.08247292993165066, volume: 0.11724998165676132, height: 0.9082998661311914}
- {id: 4, label: LEG_A, length: 0.24556948401052814, volume: 0.24565265243231346,
  height: 0.2724230254350736}
- {id: 5, label: ARM_A, length: 0.17551896647399745, volume: 0.08826766453885099,
  height: 0.6918583424607521}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
