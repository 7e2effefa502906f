id: syn-0547
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1471581716366641, volume: 0.10965827930996594, height: 0.669507575757576}
- {id: 1, label: LEG_B, length: 0.250633344890846, volume: 0.2338204592901879, height: 0.2574013157894736}
- {id: 2, label: BODY, length: 0.08561560767942787, volume: 0.19195692781013077, height: 0.6256944444444443}
- {id: 3, label: UNLABELED, length: 0.017840570234466405, volume: 0.009559389078123284,
  height: 0.7638888888888887}
- {id: 4, label: LEG_A, length: 0.2560604965926113, volume: 0.23931436105922424, height: 0.26339285714285704}
- {id: 5, label: HEAD, length: 0.08742542454810387, volume: 0.12460169212174486, height: 0.8906249999999999}
- {id: 6, label: ARM_A, length: 0.15526638441788046, volume: 0.091088891330623, height: 0.6781249999999999}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
