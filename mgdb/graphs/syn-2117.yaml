id: syn-2117
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24562380801713343, volume: 0.20511135450894485,
  height: 0.20126227208976147}
- {id: 1, label: BODY, length: 0.10528738889403837, volume: 0.22964585615188027, height: 0.543010752688172}
- {id: 2, label: ARM_A, length: 0.1906474935594317, volume: 0.10887185104052574, height: 0.8315412186379928}
- {id: 3, label: LEG_A, length: 0.25245726633029725, volume: 0.25315808689302666,
  height: 0.24169110459433046}
- {id: 4, label: HEAD_UPARM, length: 0.20598404319909921, volume: 0.20321285140562248,
  height: 0.7643896268184694}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
