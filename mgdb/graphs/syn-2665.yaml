id: syn-2665
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2307705569051431, volume: 0.08973445925323024, height: 0.6329675202305731}
- {id: 1, label: BODY_LEGS, length: 0.4200068387337388, volume: 0.7069895208057789,
  height: 0.31605301914580264}
- {id: 2, label: UNLABELED, length: 0.019475997257476164, volume: 0.008647878726218335,
  height: 0.6815578465063001}
- {id: 3, label: HEAD, length: 0.09801039288938487, volume: 0.10265540746769763, height: 0.7779209621993128}
- {id: 4, label: ARM_A, length: 0.231736214214257, volume: 0.09197273374707499, height: 0.8273932253313696}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
