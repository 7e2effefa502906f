id: syn-4465
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 915
nodes:
- {id: 0, label: ARM_B, length: 0.12424675201181985, volume: 0.08917086737354424,
  height: 0.6747076023391814}
- {id: 1, label: HEAD_UPARM, length: 0.11700204901833433, volume: 0.18807578654614984,
  height: 0.8811728395061729}
- {id: 2, label: LEG_B, length: 0.2776726962494556, volume: 0.244654962628194, height: 0.2567966903073285}
- {id: 3, label: BODY, length: 0.08161526017091526, volume: 0.13219189987832433, height: 0.653846153846154}
- {id: 4, label: LEG_A, length: 0.24827190215862785, volume: 0.22883712845471926,
  height: 0.2784237726098191}
- {id: 5, label: ARM_A, length: 0.15119134039084706, volume: 0.11706935511906831,
  height: 0.664021164021164}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
