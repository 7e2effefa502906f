id: syn-0221
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.18871806896527318, volume: 0.11078895162520981,
  height: 0.8146031746031746}
- {id: 1, label: LEG_B, length: 0.27338427107988333, volume: 0.25408209980161756,
  height: 0.28053830227743254}
- {id: 2, label: BODY, length: 0.08254508044285114, volume: 0.19746680909507094, height: 0.7214285714285715}
- {id: 3, label: HEAD_UPARM, length: 0.2076301768426109, volume: 0.20814893941706086,
  height: 0.9602721088435374}
- {id: 4, label: LEG_A, length: 0.24772240266938134, volume: 0.22951320006104076,
  height: 0.4657596371882087}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
