id: syn-1385
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.2053040068666546, volume: 0.11018628616726121, height: 0.8070715962441315}
- {id: 1, label: LEG_B, length: 0.24685459476785074, volume: 0.2508917954815696, height: 0.3054577464788733}
- {id: 2, label: BODY, length: 0.08004323799505551, volume: 0.1804729818998547, height: 0.73302034428795}
- {id: 3, label: HEAD_UPARM, length: 0.2072598260297953, volume: 0.21125644074514469,
  height: 0.9459423205902079}
- {id: 4, label: LEG_A, length: 0.2605383343406439, volume: 0.24719249570616994, height: 0.31072147168726644}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
