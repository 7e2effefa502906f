id: syn-2656
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17227972109717082, volume: 0.10167477039438141,
  height: 0.8342803030303031}
- {id: 1, label: LEG_B, length: 0.23450577622429894, volume: 0.24764991896272284,
  height: 0.39169621749408967}
- {id: 2, label: BODY, length: 0.07736176634067472, volume: 0.1783900594273366, height: 0.5887586805555556}
- {id: 3, label: HEAD, length: 0.07849047157644419, volume: 0.11431658562938952, height: 0.7702205882352942}
- {id: 4, label: ARM_A, length: 0.17227972109717085, volume: 0.09983792544570502,
  height: 0.8342803030303031}
- {id: 5, label: LEG_A, length: 0.2650825436642405, volume: 0.25813074014046467, height: 0.2311975890985325}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
