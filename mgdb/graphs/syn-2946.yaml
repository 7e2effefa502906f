id: syn-2946
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21758007540735708, volume: 0.20003001200480194,
  height: 0.2738095238095238}
- {id: 1, label: BODY, length: 0.09741010325422925, volume: 0.2505252100840336, height: 0.661607142857143}
- {id: 2, label: ARM_B, length: 0.18404092218530774, volume: 0.10489195678271308,
  height: 0.6879251700680272}
- {id: 3, label: LEG_A, length: 0.23209237157261883, volume: 0.22704081632653061,
  height: 0.2645772594752187}
- {id: 4, label: HEAD, length: 0.08778149515454521, volume: 0.11532112845138055, height: 0.9090608465608466}
- {id: 5, label: ARM_A, length: 0.18109503242594194, volume: 0.10219087635054022,
  height: 0.8267006802721089}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
