id: syn-1705
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.032305700521923775, volume: 0.002324905550712002,
  height: 0.7377777777777776}
- {id: 1, label: UNLABELED, length: 0.017971773975853245, volume: 0.0012593238399690012,
  height: 0.7499999999999999}
- {id: 2, label: ARM_B, length: 0.15433019835142456, volume: 0.10278019955439309,
  height: 0.8239682539682539}
- {id: 3, label: BODY, length: 0.07559652271089415, volume: 0.1838612806354742, height: 0.6933333333333335}
- {id: 4, label: UNLABELED, length: 0.013402305505676256, volume: 0.006006006006006006,
  height: 0.8014814814814814}
- {id: 5, label: HEAD, length: 0.06957141590463127, volume: 0.11886079628015112, height: 0.9126984126984127}
- {id: 6, label: ARM_A, length: 0.15631129731139298, volume: 0.0936743194807711, height: 0.814712643678161}
- {id: 7, label: LEG_B, length: 0.24742235613213726, volume: 0.24556814879395522,
  height: 0.2888888888888889}
- {id: 8, label: LEG_A, length: 0.23308842958606657, volume: 0.24566501985856823,
  height: 0.3}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [7, 8]
