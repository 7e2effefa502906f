id: syn-2238
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16596197159480167, volume: 0.10637975450825884,
  height: 0.8384046052631579}
- {id: 1, label: LEG_B, length: 0.23187530561422617, volume: 0.24503712683739962,
  height: 0.414264828738513}
- {id: 2, label: BODY, length: 0.07087887631438013, volume: 0.16366116078193668, height: 0.6845029239766082}
- {id: 3, label: HEAD, length: 0.1406445734414704, volume: 0.1435823609637824, height: 0.9263157894736839}
- {id: 4, label: ARM_A, length: 0.1689281986838415, volume: 0.10137899681769966, height: 0.8384046052631579}
- {id: 5, label: LEG_A, length: 0.22171107435128015, volume: 0.23996060009092288,
  height: 0.27724897349757366}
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
