id: syn-1736
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.21522044602759183, volume: 0.09651525167626783,
  height: 0.7666028097062579}
- {id: 1, label: LEG_B, length: 0.2142514490321392, volume: 0.2263669846066673, height: 0.2720306513409962}
- {id: 2, label: LOWBODY, length: 0.06537217210796008, volume: 0.13221267352913402,
  height: 0.5872518286311391}
- {id: 3, label: HEAD, length: 0.08800709921626225, volume: 0.12173009727075268, height: 0.8703304597701151}
- {id: 4, label: BODY, length: 0.01701836573221606, volume: 0.016526584191141752,
  height: 0.7088122605363983}
- {id: 5, label: LEG_A, length: 0.23332127472766498, volume: 0.31986023231655497,
  height: 0.28078817733990147}
- {id: 6, label: ARM_A, length: 0.16680919315616555, volume: 0.08678817640948154,
  height: 0.871131741821397}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
