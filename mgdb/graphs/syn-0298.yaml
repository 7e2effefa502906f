id: syn-0298
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1820701990578819, volume: 0.09558245558874391, height: 0.7311507936507936}
- {id: 1, label: BODY, length: 0.0865154687628861, volume: 0.221191636535136, height: 0.660011574074074}
- {id: 2, label: LEG_B, length: 0.24801590289782427, volume: 0.25436252161609807,
  height: 0.2534979423868312}
- {id: 3, label: HEAD, length: 0.07793242172821677, volume: 0.10957396635749096, height: 0.8949652777777777}
- {id: 4, label: ARM_A, length: 0.17128597523014655, volume: 0.09306712781009274,
  height: 0.8118686868686869}
- {id: 5, label: LEG_A, length: 0.23418003232304446, volume: 0.22622229209243827,
  height: 0.2709490740740741}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
