id: syn-1833
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18634774655794908, volume: 0.10721062618595827,
  height: 0.7988571428571428}
- {id: 1, label: LEG_B, length: 0.21180185079904895, volume: 0.23529411764705885,
  height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.07973572443011138, volume: 0.19563567362428846, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.0747985622495465, volume: 0.11603415559772297, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.2609683694053951, volume: 0.2401328273244782, height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.18634774655794903, volume: 0.10569259962049336,
  height: 0.7988571428571428}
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
