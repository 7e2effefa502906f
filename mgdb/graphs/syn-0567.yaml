id: syn-0567
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22597138549593274, volume: 0.08893541988097861,
  height: 0.8091029606716745}
- {id: 1, label: BODY, length: 0.017390478693291224, volume: 0.013445007714348688,
  height: 0.7945205479452054}
- {id: 2, label: HEAD, length: 0.10331334817698025, volume: 0.10844170156491072, height: 0.904109589041096}
- {id: 3, label: BODY_LEGS, length: 0.40546193635529837, volume: 0.687789288075821,
  height: 0.3773972602739726}
- {id: 4, label: ARM_A, length: 0.24786285127849741, volume: 0.10138858276394092,
  height: 0.8078040680780406}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
