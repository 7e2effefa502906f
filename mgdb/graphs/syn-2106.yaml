id: syn-2106
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.022686131624706785, volume: 0.0006863941427699817,
  height: 0.8380281690140845}
- {id: 1, label: ARM_B, length: 0.1897209918934604, volume: 0.11043319097010372, height: 0.8763693270735525}
- {id: 2, label: LEG_B, length: 0.2386287920500041, volume: 0.22956070774862722, height: 0.29588383011245767}
- {id: 3, label: BODY, length: 0.07049804705853045, volume: 0.18029286150091517, height: 0.6975184439973173}
- {id: 4, label: HEAD, length: 0.07287182765278213, volume: 0.12385600976205002, height: 0.9074446680080485}
- {id: 5, label: LEG_A, length: 0.22050277778123176, volume: 0.24885600976205005,
  height: 0.2891591976099018}
- {id: 6, label: ARM_A, length: 0.18509143193928437, volume: 0.10631482611348383,
  height: 0.9014084507042254}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
