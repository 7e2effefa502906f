id: syn-2674
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.2210628679920581, volume: 0.23087304058963978, height: 0.4552845528455282}
- {id: 1, label: ARM_B, length: 0.1703134809346691, volume: 0.10329077130696565, height: 0.7154471544715447}
- {id: 2, label: BODY, length: 0.07677629043871266, volume: 0.18675386691581025, height: 0.6958393113342898}
- {id: 3, label: LEG_A, length: 0.26918269464402966, volume: 0.28277795079414514,
  height: 0.2766485998193315}
- {id: 4, label: HEAD, length: 0.0758943146973216, volume: 0.10816983286618916, height: 0.9077743902439025}
- {id: 5, label: ARM_A, length: 0.1867703512932089, volume: 0.08813453752725009, height: 0.6910569105691059}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
