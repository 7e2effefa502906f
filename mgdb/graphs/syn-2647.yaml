id: syn-2647
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1729151943402462, volume: 0.10653545833779011, height: 0.8295795795795795}
- {id: 1, label: LEG_B, length: 0.25333168957807495, volume: 0.24291368060755159,
  height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.07614957215474402, volume: 0.17734517060648194, height: 0.6427364864864864}
- {id: 3, label: HEAD, length: 0.08603657692793872, volume: 0.11787356936570753, height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.2328949307687991, volume: 0.2506150390416087, height: 0.28349626221966656}
- {id: 5, label: ARM_A, length: 0.178672036230197, volume: 0.10471708204085999, height: 0.8294375456537618}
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
