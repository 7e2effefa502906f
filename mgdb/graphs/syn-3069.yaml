id: syn-3069
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17239296235068052, volume: 0.10607659831121832,
  height: 0.8102292768959435}
- {id: 1, label: LEG_B, length: 0.24395116497498365, volume: 0.23190591073582628,
  height: 0.27195517030032396}
- {id: 2, label: BODY, length: 0.08169048440748053, volume: 0.20182448733413752, height: 0.6730681298582534}
- {id: 3, label: HEAD, length: 0.07866934424903714, volume: 0.11346501809408925, height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.2538232650664216, volume: 0.24374246079613993, height: 0.26724279835390946}
- {id: 5, label: ARM_A, length: 0.16947277895139676, volume: 0.10298552472858866,
  height: 0.8102292768959435}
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
