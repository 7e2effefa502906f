id: syn-2700
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19717703166593167, volume: 0.10408560311284047,
  height: 0.5761083743842365}
- {id: 1, label: HEAD, length: 0.07214277605155266, volume: 0.1088413316039775, height: 0.7580459770114942}
- {id: 2, label: BODY, length: 0.09270846033843107, volume: 0.19401210549070472, height: 0.5636128014424162}
- {id: 3, label: LEG_B, length: 0.252026485337812, volume: 0.24470384781668827, height: 0.22572047309678492}
- {id: 4, label: ARM_A, length: 0.1542718650542773, volume: 0.08646779074794639, height: 0.8387831946095917}
- {id: 5, label: LEG_A, length: 0.23167338155199518, volume: 0.2618893212278426, height: 0.24121627129697573}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
