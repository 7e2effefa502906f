id: syn-0125
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23779267460577283, volume: 0.10684521022567656,
  height: 0.8468296409472883}
- {id: 1, label: BODY_LEGS, length: 0.41698353301964197, volume: 0.6732840153572432,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.10743111776881235, volume: 0.11461747354621221, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.2377926746057728, volume: 0.10525330087086807, height: 0.8468296409472883}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
