id: syn-0621
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.21141367400581682, volume: 0.1714002642007926, height: 0.6855468749999999}
- {id: 1, label: LEG_B, length: 0.21830004332546002, volume: 0.21081021576398062,
  height: 0.25073902027027023}
- {id: 2, label: BODY, length: 0.0704083127537541, volume: 0.1503742844561867, height: 0.6325334821428571}
- {id: 3, label: HEAD, length: 0.08625576709474747, volume: 0.1207617789520035, height: 0.8818359374999999}
- {id: 4, label: ARM_A, length: 0.1966560279297723, volume: 0.15808014090708938, height: 0.6976318359374999}
- {id: 5, label: LEG_A, length: 0.21696617489044942, volume: 0.18857331571994715,
  height: 0.24469150641025636}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
