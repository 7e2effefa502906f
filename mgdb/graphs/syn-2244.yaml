id: syn-2244
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17306923582682407, volume: 0.11504492742492896,
  height: 0.8410560344827586}
- {id: 1, label: BODY, length: 0.07482503201548318, volume: 0.1496812840795638, height: 0.6418269230769229}
- {id: 2, label: HEAD, length: 0.08934428862060567, volume: 0.13462867675293758, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.2423332160898683, volume: 0.25681591275631677, height: 0.30222039473684204}
- {id: 4, label: ARM_A, length: 0.1726173164422224, volume: 0.11228016281391598, height: 0.842133620689655}
- {id: 5, label: LEG_A, length: 0.2478109110049964, volume: 0.231549036172337, height: 0.2801339285714285}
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
