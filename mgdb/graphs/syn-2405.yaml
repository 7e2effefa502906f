id: syn-2405
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+lunge_l+knee_raised_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: lunge_l
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14822045693406274, volume: 0.1079843914152784, height: 0.6838235294117647}
- {id: 1, label: LEG_B, length: 0.231075551786134, volume: 0.2375056280954525, height: 0.27260348583877997}
- {id: 2, label: BODY, length: 0.0865435509731467, volume: 0.18985441993096203, height: 0.6253063725490197}
- {id: 3, label: HEAD, length: 0.0912374573458189, volume: 0.12456851268197508, height: 0.8814878892733565}
- {id: 4, label: ARM_A, length: 0.20011553004584892, volume: 0.11158637250487768,
  height: 0.7155330882352942}
- {id: 5, label: LEG_A, length: 0.24280745291498876, volume: 0.22850067537145427,
  height: 0.2601626016260162}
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
