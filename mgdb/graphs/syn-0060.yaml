id: syn-0060
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18572954889315615, volume: 0.10037232392181197,
  height: 0.7572156196943971}
- {id: 1, label: LEG_B, length: 0.22681034488528554, volume: 0.22944461681663048,
  height: 0.26379010589536905}
- {id: 2, label: LOWBODY, length: 0.06501679467145112, volume: 0.1591684765746199,
  height: 0.5954279638490164}
- {id: 3, label: BODY, length: 0.0227990532325277, volume: 0.03304374806081291, height: 0.7192982456140351}
- {id: 4, label: HEAD, length: 0.08520916158036144, volume: 0.11030096183679802, height: 0.8771929824561404}
- {id: 5, label: LEG_A, length: 0.24054409461643403, volume: 0.30251318647223086,
  height: 0.2668337510442774}
- {id: 6, label: ARM_A, length: 0.17389100212078398, volume: 0.06515668631709587,
  height: 0.8622482131254062}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
