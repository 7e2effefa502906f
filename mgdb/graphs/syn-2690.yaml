id: syn-2690
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18259093108309787, volume: 0.09881422924901184,
  height: 0.8019179894179894}
- {id: 1, label: LEG_B, length: 0.2422823470945206, volume: 0.2601217818609123, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07127543615553884, volume: 0.1824591389808781, height: 0.6792717086834735}
- {id: 3, label: HEAD, length: 0.07897800748922429, volume: 0.11206067727806857, height: 0.8981481481481483}
- {id: 4, label: LEG_A, length: 0.2422823470945206, volume: 0.2492255100950753, height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.18259093108309785, volume: 0.09731866253605383,
  height: 0.8019179894179894}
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
