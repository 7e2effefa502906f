id: syn-2225
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1707493268075578, volume: 0.13118423998209086, height: 0.6831501831501829}
- {id: 1, label: LEG_B, length: 0.13964829911094265, volume: 0.08163569882844562,
  height: 0.4107692307692307}
- {id: 2, label: LEG_A, length: 0.08370832567093055, volume: 0.11491679725393628,
  height: 0.5647130647130646}
- {id: 3, label: BODY, length: 0.08032312559604785, volume: 0.15364525035445117, height: 0.6727716727716729}
- {id: 4, label: LEG_A, length: 0.26445684082047555, volume: 0.2700544735467502, height: 0.2824873539159254}
- {id: 5, label: UNLABELED, length: 0.013019358130078795, volume: 0.006492052831878217,
  height: 0.7692307692307692}
- {id: 6, label: HEAD, length: 0.09643081038099793, volume: 0.14663084844414595, height: 0.8910256410256411}
- {id: 7, label: ARM_A, length: 0.15166391348296876, volume: 0.09544063875830161,
  height: 0.7082051282051282}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
