id: syn-1454
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19540689052485338, volume: 0.10482438157714911,
  height: 0.5753449527959331}
- {id: 1, label: HEAD, length: 0.08311062117841977, volume: 0.11165778324449913, height: 0.7712191358024693}
- {id: 2, label: BODY, length: 0.09569116262128154, volume: 0.22659559928932624, height: 0.5616140832190214}
- {id: 3, label: LEG_B, length: 0.23806061194026362, volume: 0.22919229192291926,
  height: 0.21702919851067998}
- {id: 4, label: ARM_A, length: 0.1545605294479783, volume: 0.07954079540795408, height: 0.8392775491540924}
- {id: 5, label: LEG_A, length: 0.23317018428720346, volume: 0.24818914855815227,
  height: 0.25037411148522265}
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
