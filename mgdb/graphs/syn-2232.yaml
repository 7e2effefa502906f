id: syn-2232
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.15637352411822517, volume: 0.10806798782750687,
  height: 0.6832107843137254}
- {id: 1, label: HEAD, length: 0.10019536757758042, volume: 0.14792548059081126, height: 0.8741830065359478}
- {id: 2, label: LEG_B, length: 0.2475368978075262, volume: 0.266161953536703, height: 0.2791467938526761}
- {id: 3, label: BODY, length: 0.08022984315090657, volume: 0.15846507830475765, height: 0.6253501400560225}
- {id: 4, label: ARM_A, length: 0.16808096892241892, volume: 0.1062124248496994, height: 0.6397058823529411}
- {id: 5, label: LEG_A, length: 0.24758339842334265, volume: 0.21316707489052178,
  height: 0.2489944695827049}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
