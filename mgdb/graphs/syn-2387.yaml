id: syn-2387
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16971856629173254, volume: 0.09654200059364798,
  height: 0.7368421052631579}
- {id: 1, label: BODY, length: 0.08935645952051414, volume: 0.1861086375779163, height: 0.6718266253869968}
- {id: 2, label: LEG_B, length: 0.24807369728813855, volume: 0.23397150489759572,
  height: 0.2673572228443448}
- {id: 3, label: HEAD, length: 0.08017131519327375, volume: 0.12993469872365687, height: 0.9004934210526315}
- {id: 4, label: ARM_A, length: 0.16682094267340858, volume: 0.1199168892846542, height: 0.6818609022556391}
- {id: 5, label: LEG_A, length: 0.24585901903293234, volume: 0.23352626892252895,
  height: 0.28289473684210525}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
