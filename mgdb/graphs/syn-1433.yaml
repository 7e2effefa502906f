id: syn-1433
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.22516127746976514, volume: 0.240870976467406, height: 0.3943376068376068}
- {id: 1, label: ARM_B, length: 0.1824688672252104, volume: 0.09697051663510954, height: 0.8084693084693084}
- {id: 2, label: BODY, length: 0.0725414243285768, volume: 0.19367054368406816, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.08967898188734963, volume: 0.11631052204490128, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.24768058186388767, volume: 0.2602109818771977, height: 0.25393162393162394}
- {id: 5, label: ARM_A, length: 0.18246886722521038, volume: 0.09196645929131729,
  height: 0.8084693084693084}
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
