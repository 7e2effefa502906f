id: syn-2191
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18040639673670628, volume: 0.11246520725193711,
  height: 0.8427601809954751}
- {id: 1, label: LEG_B, length: 0.24239330082230656, volume: 0.24170616113744076,
  height: 0.40364265364265367}
- {id: 2, label: BODY, length: 0.07409398229323357, volume: 0.17136838937786805, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.08917740821721445, volume: 0.12713458211088544, height: 0.8903133903133903}
- {id: 4, label: ARM_A, length: 0.18216089765877927, volume: 0.11148724892800722,
  height: 0.8423831070889894}
- {id: 5, label: LEG_A, length: 0.23176801427175975, volume: 0.23583841119386142,
  height: 0.2701400254591743}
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
