id: syn-0556
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17820566529288562, volume: 0.09720193280143836,
  height: 0.8027343749999999}
- {id: 1, label: BODY, length: 0.08226169428732835, volume: 0.19620182042926174, height: 0.6260416666666666}
- {id: 2, label: HEAD, length: 0.09187513168154286, volume: 0.13192493538599842, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.23471646484880743, volume: 0.24620743903809417,
  height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.1767496558479835, volume: 0.09922463198112148, height: 0.8007812499999999}
- {id: 5, label: LEG_A, length: 0.23619138804145215, volume: 0.22923924036408586,
  height: 0.2564786585365853}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
