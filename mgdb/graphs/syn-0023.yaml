id: syn-0023
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23212530852663807, volume: 0.09691367228268973,
  height: 0.7442922374429224}
- {id: 1, label: BODY_LEGS, length: 0.4292022215024422, volume: 0.7082152974504249,
  height: 0.36544410075121514}
- {id: 2, label: HEAD, length: 0.10654716144428167, volume: 0.10064112121663933, height: 0.9031963470319636}
- {id: 3, label: ARM_A, length: 0.23212530852663807, volume: 0.094229909050246, height: 0.7442922374429224}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
