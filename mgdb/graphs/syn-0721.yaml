id: syn-0721
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16049520371667902, volume: 0.0984738776874234, height: 0.6771874999999999}
- {id: 1, label: HEAD, length: 0.08930995632475844, volume: 0.12220118079536592, height: 0.8890624999999999}
- {id: 2, label: BODY, length: 0.08403898475827104, volume: 0.1992870669488693, height: 0.6265624999999998}
- {id: 3, label: LEG_B, length: 0.2408922920786445, volume: 0.25476216998997436, height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.18285753987486736, volume: 0.10070179347220674,
  height: 0.8010253906249999}
- {id: 5, label: LEG_A, length: 0.2424060232467796, volume: 0.22457391110616018, height: 0.2564786585365853}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
