id: syn-0421
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22775586511245946, volume: 0.10184777826660801,
  height: 0.7503805175038052}
- {id: 1, label: BODY_LEGS, length: 0.40363881096288046, volume: 0.6779586449626045,
  height: 0.37079173438588336}
- {id: 2, label: HEAD, length: 0.11540219110705224, volume: 0.11812582490101187, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.2532031328176078, volume: 0.10206775186977562, height: 0.732876712328767}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
