id: syn-2965
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02498900144548169, volume: 0.0007324397568300008,
  height: 0.559493670886076}
- {id: 1, label: ARM_B, length: 0.12606903615731166, volume: 0.0964623159745111, height: 0.6815263254448723}
- {id: 2, label: LEG_B, length: 0.24388752245249154, volume: 0.24170511975390024,
  height: 0.26676043131739346}
- {id: 3, label: BODY, length: 0.021073311424276195, volume: 0.028052442686589026,
  height: 0.7637130801687765}
- {id: 4, label: HEAD_UPARM, length: 0.08193235942746876, volume: 0.14985717424741818,
  height: 0.8924050632911392}
- {id: 5, label: LOWBODY, length: 0.07448404487154936, volume: 0.15974511096462315,
  height: 0.6452883263009844}
- {id: 6, label: LEG_A, length: 0.24072806103361105, volume: 0.23159745110964622,
  height: 0.25061533052039386}
- {id: 7, label: ARM_A, length: 0.1868366631878096, volume: 0.09184794550648209, height: 0.6708860759493672}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
